/**
 * @file paths.h
 * @brief Where the default config files are: $AUV_SMC_CONFIG_DIR, ./config, or the installed copy.
 */
#ifndef AUV_PATHS_H
#define AUV_PATHS_H

#include <stddef.h>

#ifndef AUV_DATADIR
#define AUV_DATADIR "/usr/local/share/auv-smc"
#endif
#ifndef AUV_VERSION
#define AUV_VERSION "0.1.0"
#endif

/** Path of config file `rel` (e.g. "vehicle/remus100.yaml"), written into buf. */
const char *paths_config(const char *rel, char *buf, size_t size);

#endif
