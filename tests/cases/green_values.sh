#!/usr/bin/env bash
# bics green prints the kernels' values: asserted as numbers within a tolerance.
#  - one wall, regular part at the source at height h = 2: diag(-3/(2h), -3/(4h), -3/(4h)) (Blake 1971);
#  - two walls W = 2, mid-plane, regular part along the walls -1.33882811...: Faxen's coefficient
#    -(3/4) l G' = 1.00412 (l = W/2 = 1), and the fast kernel at 1e-8 equals the exact one to 1e-8.
#   green_values.sh BICS MPIEXEC SOURCE_DIR
set -euo pipefail
bics=$1
fail() { echo "FAILED: $*"; exit 1; }
entry() {  # entry ROW COL ARGS...: the tensor's entry
  local r=$1 c=$2
  shift 2
  "$bics" green "$@" | awk -v r="$r" -v c="$c" '!/^#/ { n++; if (n == r) print $c }'
}
near() {  # near VALUE WANT TOL WHAT
  awk -v v="$1" -v w="$2" -v t="$3" 'BEGIN { d = v - w; if (d < 0) d = -d; exit !(v != "" && d <= t) }' || fail "$4 = '$1', expected $2 +- $3"
}
one=(--walls one --source 2,0,0 --target 2,0,0 --regular)
near "$(entry 1 1 "${one[@]}")" -0.75 1e-14 "one wall G'_xx"
near "$(entry 2 2 "${one[@]}")" -0.375 1e-14 "one wall G'_yy"
near "$(entry 1 2 "${one[@]}")" 0 1e-14 "one wall G'_xy"
two=(--walls two --gap 2 --source 0,0,0 --target 0,0,0 --regular)
fast=$(entry 2 2 "${two[@]}" --tol 1e-8)
exact=$(entry 2 2 "${two[@]}" --exact)
near "$fast" -1.3388281 1e-7 "two walls G'_yy (fast)"
near "$fast" "$exact" 1e-8 "the fast kernel against the exact one"
near "$(awk -v g="$exact" 'BEGIN { print -0.75 * g }')" 1.00412 5e-6 "Faxen's coefficient -(3/4) l G'"
echo "green_values: all checks passed"
