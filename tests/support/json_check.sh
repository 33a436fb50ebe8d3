#!/usr/bin/env bash
# json_check.sh FILE EXPR: fails unless the Python expression EXPR, evaluated with the
# JSON document of FILE bound to `j`, is true. Prints the expression and the values.
set -euo pipefail
file=$1 expr=$2
python3 - "$file" "$expr" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
ok = eval(sys.argv[2], {"j": j})
print(f"{sys.argv[2]} -> {ok}  (run: {json.dumps(j.get('run', {}), sort_keys=True)})")
sys.exit(0 if ok else 1)
PY
