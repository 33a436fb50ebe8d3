#!/usr/bin/env bash
# deck_doc_check.sh KERF DOC: doc/deck.md must be exactly what `kerf info --deck-reference`
# prints, so the key-by-key reference never drifts from the schema the code checks.
set -euo pipefail
kerf=$1 doc=$2
if ! diff -u "$doc" <("$kerf" info --deck-reference); then
  echo "FAIL: $doc is out of date; regenerate it with: build/bin/kerf info --deck-reference > doc/deck.md"
  exit 1
fi
echo "ok: $doc matches the deck schema"
