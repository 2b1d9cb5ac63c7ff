#!/usr/bin/env bash
# Runs a Cortex-M4 image on QEMU's mps2-an386 board and returns the image's
# own exit code (passed out through semihosting SYS_EXIT_EXTENDED).
# A hung image is killed after WBC_QEMU_TIMEOUT seconds (default 60) and the
# run fails with 124, so a hang can never pass.
#   usage: qemu-m4.sh IMAGE.elf [extra qemu args...]
set -u
image=${1:?usage: qemu-m4.sh IMAGE.elf}
shift
limit=${WBC_QEMU_TIMEOUT:-60}
timeout --kill-after=5 "${limit}" \
  qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native \
    -kernel "$image" "$@"
rc=$?
if [[ $rc -eq 124 || $rc -eq 137 ]]; then
  echo "qemu-m4: $(basename "$image") did not finish within ${limit} s (hang); failing" >&2
  exit 124
fi
if [[ $rc -ne 0 ]]; then
  echo "qemu-m4: $(basename "$image") exited with code $rc" >&2
fi
exit $rc
