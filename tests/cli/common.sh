# Shared start of the CLI test scripts, sourced after `set -euo pipefail` with the script's
# name in test_name and the affmap binary as its first argument: sets affmap and work (a
# temporary folder removed on exit), and defines fail MESSAGE and synth FOLDER SEEDS.
affmap=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Prints "test_name: MESSAGE" to stderr and fails the test.
fail() { echo "$test_name: $*" >&2; exit 1; }
# Generates scenes of the seeds (e.g. 901-902) into $work/FOLDER.
synth() { "$affmap" synth --out "$work/$1" --seeds "$2" 2>/dev/null; }
