#include "paths.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

const char *paths_config(const char *rel, char *buf, size_t size)
{
    const char *env = getenv("AUV_SMC_CONFIG_DIR");
    if (env != NULL && env[0] != '\0') {
        snprintf(buf, size, "%s/%s", env, rel);
        return buf;
    }
    snprintf(buf, size, "config/%s", rel);
    if (access(buf, F_OK) == 0)
        return buf;
    snprintf(buf, size, "%s/config/%s", AUV_DATADIR, rel);
    if (access(buf, F_OK) == 0)
        return buf;
    snprintf(buf, size, "config/%s", rel); /* not found anywhere: name the local path */
    return buf;
}
