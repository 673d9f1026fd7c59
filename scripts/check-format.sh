#!/usr/bin/env bash
# The format check of .ci/run: clang-format --dry-run -Werror over every tracked C++ file of the tree
# (.clang-format; comments are never reflowed). Files listed in scripts/format-pending.txt are skipped:
# they were being changed on main when the check came; whoever next edits one formats it and drops its line.
#   scripts/check-format.sh          check
#   scripts/check-format.sh --fix    reformat the files that fail, in place
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed (scripts/install-deps.sh)" >&2; exit 1; }
mapfile -t pending < <(grep -v '^#' scripts/format-pending.txt | sed '/^$/d')
failed=()
checked=0
while IFS= read -r file; do
    skip=0
    for p in "${pending[@]}"; do [ "$file" = "$p" ] && skip=1; done
    [ "$skip" -eq 1 ] && continue
    checked=$((checked + 1))
    if ! clang-format --dry-run -Werror "$file" >/dev/null 2>&1; then
        failed+=("$file")
        [ "${1:-}" = "--fix" ] && clang-format -i "$file"
    fi
done < <(git ls-files '*.cpp' '*.h' '*.hpp' '*.c')
if [ ${#failed[@]} -gt 0 ] && [ "${1:-}" != "--fix" ]; then
    printf 'check-format: not formatted: %s\n' "${failed[@]}" >&2
    echo "check-format: run scripts/check-format.sh --fix (or clang-format -i FILE)" >&2
    exit 1
fi
echo "check-format: $checked files formatted (${#pending[@]} pending, ${#failed[@]} fixed)"
