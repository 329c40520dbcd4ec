# Shared by the shell test scripts: a scratch folder and pass/fail counting.
# Each script ends with: echo "NAME: $pass passed, $fail failed"; [ "$fail" -eq 0 ]
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
