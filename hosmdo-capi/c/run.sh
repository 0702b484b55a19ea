#!/usr/bin/env bash
# Compiles the C example and the C bad-call tests with the system C compiler against what
# `cargo xtask dist` produced (target/include/hosmdo_capi.h, target/release/libhosmdo_capi.a),
# strictly (-std=c99 -Wall -Wextra -Werror -pedantic), then again under
# -fsanitize=address,undefined, and runs both builds. The example's Table 2 must agree with
# the figures the FMU loop gets (README), within the tolerances below.
set -euo pipefail
cd "$(dirname "$0")/../.."
CC=${CC:-gcc}
OUT=target/capi-c
mkdir -p "$OUT"
for f in target/include/hosmdo_capi.h target/release/libhosmdo_capi.a; do
    [[ -f $f ]] || { echo "$f is missing: run cargo xtask dist first" >&2; exit 1; }
done
STRICT=(-std=c99 -Wall -Wextra -Werror -pedantic -I target/include)
LIBS=(target/release/libhosmdo_capi.a -lm -lpthread -ldl)
SAN=(-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

for prog in test_capi paper_scenario; do
    "$CC" "${STRICT[@]}" -O2 "hosmdo-capi/c/$prog.c" "${LIBS[@]}" -o "$OUT/$prog"
    "$CC" "${STRICT[@]}" "${SAN[@]}" "hosmdo-capi/c/$prog.c" "${LIBS[@]}" -o "$OUT/${prog}_san"
done
# The shared library links too.
"$CC" "${STRICT[@]}" hosmdo-capi/c/test_capi.c -L target/release -lhosmdo_capi -lm -o "$OUT/test_capi_so"

echo "-- C bad-call tests"
"$OUT/test_capi"
echo "-- C bad-call tests, address and undefined-behaviour sanitizers"
"$OUT/test_capi_san"
LD_LIBRARY_PATH=target/release "$OUT/test_capi_so" | tail -1

echo "-- the header as C++ (extern \"C\")"
printf '#include "hosmdo_capi.h"\nint main() { return hosmdo_state_size() > 0 ? 0 : 1; }\n' |
    "${CXX:-g++}" -std=c++11 -Wall -Wextra -Werror -pedantic -I target/include -x c++ - -x none \
        target/release/libhosmdo_capi.a -lm -lpthread -ldl -o "$OUT/cxx_header"
"$OUT/cxx_header"

echo "-- C example: the paper's scenario at 1 ms (sanitized build for implicit only)"
"$OUT/paper_scenario_san" implicit > /dev/null
"$OUT/paper_scenario" | tee "$OUT/table2.txt"
# The FMU loop's figures (README, cosim.py Gauss-Seidel, 1 ms) and the relative tolerance:
# implicit is insensitive to the plant's integrator (the FMU plant solves the actuator exactly,
# this one by RK4); the explicit schemes amplify that difference by a few per cent.
awk '
BEGIN {
    want["implicit"] = "1.424e-4 3.828e-5 4.895e-5"; tol["implicit"] = 0.01
    want["taylor"] = "0.00119 0.00262 0.00169";      tol["taylor"] = 0.10
    want["euler"] = "0.00911 0.00517 0.0125";        tol["euler"] = 0.05
    bad = 0; seen = 0
}
$1 == "proposed," && ($2 in want) {
    seen++
    split(want[$2], w, " ")
    for (i = 1; i <= 3; i++) {
        rel = ($(i + 2) - w[i]) / w[i]; if (rel < 0) rel = -rel
        if (rel > tol[$2]) { printf "%s channel %d: %g vs the FMU loop'"'"'s %g\n", $2, i, $(i + 2), w[i]; bad = 1 }
    }
}
END { if (seen != 3) { print "Table 2 rows missing"; bad = 1 } ; if (bad) exit 1; print "Table 2 agrees with the FMU loop" }
' "$OUT/table2.txt"
