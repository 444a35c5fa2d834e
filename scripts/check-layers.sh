#!/usr/bin/env bash
# The layers of docs/architecture.md, checked on every include of src/ against each folder's
# allow-list (scripts/check_layers.py says what each layer may include). The build keeps the
# layers apart too: a folder's private headers are on no other folder's include path, GL's and
# Cairo's folders only on their backends'. Prints each include that breaks a rule and exits 1
# if any does. Usage: scripts/check-layers.sh [SOURCE_ROOT]
set -euo pipefail
exec /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/check_layers.py" "$@"
