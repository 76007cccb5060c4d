#!/usr/bin/env bash
# Dear ImGui 1.86's sources for the browser build, from Debian's own source package (the same
# version as libimgui-dev, whose libimgui.a is x86 code). Unpacked into DEST (a build folder;
# never committed). Uses a private apt sources dir so the machine's apt configuration is untouched.
#   bash app/web/fetch_imgui.sh DEST     -> DEST/imgui/imgui.cpp, DEST/imgui/backends/...
set -euo pipefail
dest=$1
if [ -f "$dest/imgui/imgui.cpp" ]; then exit 0; fi
mkdir -p "$dest"
dest=$(cd "$dest" && pwd)
apt_dir="$dest/apt"
mkdir -p "$apt_dir/lists/partial" "$apt_dir/parts" "$apt_dir/download"
cat > "$apt_dir/parts/imgui-src.sources" <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
apt_opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt_dir/parts"
          -o "Dir::State::Lists=$apt_dir/lists" -o Debug::NoLocking=1)
apt-get "${apt_opts[@]}" -qq update
(cd "$apt_dir/download" && apt-get "${apt_opts[@]}" -qq source --download-only imgui >/dev/null)
tarball=$(ls "$apt_dir"/download/imgui_1.86*.orig.tar.* | head -n1)
rm -rf "$dest/imgui.tmp" && mkdir -p "$dest/imgui.tmp"
tar -xf "$tarball" -C "$dest/imgui.tmp" --strip-components=1
rm -rf "$dest/imgui" && mv "$dest/imgui.tmp" "$dest/imgui"
echo "ImGui sources: $dest/imgui (from $(basename "$tarball"))" >&2
