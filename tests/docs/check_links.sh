#!/usr/bin/env bash
# Docs.EveryRelativeLinkResolves: every relative link and image in every tracked .md file
# ([text](path), ![alt](path), also path#anchor) names a file or folder that exists, relative to
# the .md file's folder. Links in fenced code blocks and inline code are not links; http(s),
# mailto and in-page #anchors are not checked.
#   check_links.sh SOURCE_DIR
set -uo pipefail
root=$(cd "$1" && pwd)
cd "$root"
if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git -C "$root" ls-files -co --exclude-standard -- '*.md')
else
  mapfile -t files < <(find . -name '*.md' -not -path './build*' -printf '%P\n')
fi
[ ${#files[@]} -gt 0 ] || { echo "FAIL: no .md files under $root" >&2; exit 1; }
bad=0 links=0
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  dir=$(dirname "$f")
  # Drop fenced code blocks and inline code spans, then list the link targets one per line.
  while IFS= read -r target; do
    [ -n "$target" ] || continue
    case "$target" in http://*|https://*|mailto:*|'#'*) continue ;; esac
    path=${target%%#*}
    path=${path%% *}   # [x](path "title")
    links=$((links + 1))
    if [ ! -e "$dir/$path" ]; then
      echo "$f: broken link ($target): $dir/$path does not exist" >&2
      bad=$((bad + 1))
    fi
  done < <(awk '/^[[:space:]]*```/ { fence = !fence; next } !fence { gsub(/`[^`]*`/, ""); print }' "$f" |
           grep -o '\]([^)]*)' | sed 's/^](//; s/)$//')
done
echo "${#files[@]} .md files, $links relative links, $bad broken"
[ "$bad" = 0 ]
