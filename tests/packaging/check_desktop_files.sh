#!/usr/bin/env bash
# The desktop entry and the AppStream metainfo pass their validators; icons exist at every size.
set -euo pipefail
dir="$1/packaging"
desktop-file-validate "$dir/io.github.sparsedg.Studio.desktop"
appstreamcli validate --no-net --pedantic "$dir/io.github.sparsedg.Studio.metainfo.xml"
for s in 16 32 48 64 128 256; do
  file "$dir/icons/io.github.sparsedg.Studio-$s.png" | grep -q "$s x $s" || { echo "icon $s wrong"; exit 1; }
done
echo "desktop file, metainfo and icons: ok"
