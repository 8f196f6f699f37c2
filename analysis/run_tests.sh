#!/usr/bin/env bash
# The analysis test suite: creates analysis/.venv if missing, then runs pytest on
# analysis/tests. Extra arguments go to pytest. Exit code 0 on success.
# The OpenFOAM smoke test in it runs only where OpenFOAM is installed (skipped otherwise, with
# the reason); THERMOSPH_SKIP_OPENFOAM=1 skips it explicitly.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$here/setup_venv.sh"
cd "$here/.."
exec "$here/.venv/bin/python" -m pytest -q -rs "$here/tests" "$@"
