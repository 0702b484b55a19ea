#!/usr/bin/env bash
# Builds the no_std consumer of hosmdo-control (panic = abort, linked by the system C
# compiler) and fails if std, an allocator or unwinding made it in, or if it does not run.
set -euo pipefail
cd "$(dirname "$0")"
TARGET_DIR=${CARGO_TARGET_DIR:-../../target/nostd-check}
cargo build --quiet --release --locked --target-dir "$TARGET_DIR"
BIN="$TARGET_DIR/release/hosmdo-nostd-check"
"$BIN" || { echo "no_std check: the controller did not run (exit $?)" >&2; exit 1; }
SYMS=$(nm -C "$BIN")
if grep -Eq '(^|[ <])std::' <<<"$SYMS"; then
    echo "no_std check: std symbols in the binary of a #![no_std] consumer:" >&2
    grep -E '(^|[ <])std::' <<<"$SYMS" | head >&2
    exit 1
fi
if grep -Eq ' U (malloc|calloc|realloc|free|__rust_alloc|_Unwind_Resume)(@|$)' <<<"$SYMS"; then
    echo "no_std check: an allocator or unwinder is referenced:" >&2
    grep -E ' U (malloc|calloc|realloc|free|__rust_alloc|_Unwind_Resume)' <<<"$SYMS" >&2
    exit 1
fi
grep -q 'hosmdo_control::' <<<"$SYMS" || { echo "no_std check: hosmdo_control is not in the binary" >&2; exit 1; }
echo "no_std check: hosmdo-control links into a no_std, panic=abort program without std or an allocator"
