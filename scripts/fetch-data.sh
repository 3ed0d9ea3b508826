#!/usr/bin/env bash
# Unpacks CGAL's test meshes (data/meshes of libcgal-demo's data.tar.gz) into
# RENKA_DATA_DIR (default ~/.cache/renka/meshes), outside the repository.
set -euo pipefail
dest=${RENKA_DATA_DIR:-$HOME/.cache/renka/meshes}
if [ -f "$dest/elephant.off" ] && [ -f "$dest/fandisk.off" ]; then
  exit 0
fi
archive=$(dpkg -L libcgal-demo 2>/dev/null | grep '/data.tar.gz$' | head -n 1 || true)
if [ -z "$archive" ] || [ ! -f "$archive" ]; then
  echo "fetch-data: libcgal-demo's data.tar.gz not found; run scripts/install-deps.sh" >&2
  exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tar -xzf "$archive" -C "$tmp" --wildcards 'data/meshes/*'
mkdir -p "$dest"
cp -r "$tmp"/data/meshes/. "$dest"/
echo "fetch-data: meshes in $dest"
