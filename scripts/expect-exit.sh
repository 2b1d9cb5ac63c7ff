#!/usr/bin/env bash
# Runs a command and succeeds only if it exits with exactly the expected code.
# Used to prove a harness fails when it should (a plain WILL_FAIL would also
# pass on the wrong failure, e.g. an emulator that did not start).
#   usage: expect-exit.sh EXPECTED_CODE COMMAND [ARGS...]
set -u
expected=${1:?usage: expect-exit.sh EXPECTED_CODE COMMAND [ARGS...]}
shift
"$@"
actual=$?
if [[ $actual -ne $expected ]]; then
  echo "expect-exit: '$*' exited with $actual, expected $expected" >&2
  exit 1
fi
echo "expect-exit: exited with $expected as expected"
