#!/usr/bin/env bash
# Create analysis/.venv when missing and install analysis/requirements.txt into it.
#   analysis/setup_venv.sh [--force]
# Prints nothing but errors when the venv is already up to date. Needs python3 (>= 3.9) with
# the venv module (Debian: apt-get install -y python3-venv).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="$here/.venv"
req="$here/requirements.txt"
stamp="$venv/.requirements.sha256"
py="${PYTHON:-python3}"

if [ "${1:-}" = "--force" ]; then rm -rf "$venv"; fi
if [ ! -x "$venv/bin/python" ]; then
    echo "setup_venv: creating $venv" >&2
    if ! "$py" -m venv "$venv"; then
        echo "setup_venv: '$py -m venv' failed (Debian: apt-get install -y python3-venv)" >&2
        rm -rf "$venv"; exit 1
    fi
fi
want="$(sha256sum "$req" | cut -d' ' -f1)"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    echo "setup_venv: installing $req" >&2
    "$venv/bin/python" -m pip install --quiet --upgrade pip >&2
    "$venv/bin/python" -m pip install --quiet -r "$req" >&2
    echo "$want" > "$stamp"
fi
