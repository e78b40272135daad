# Real scans for the first-picture tests (Testing/Python/TestPointGIFirstPicture.py):
# CGAL's example data ship in Debian's libcgal-demo (data.tar.gz, 24 MB .deb). Only
# the files the tests open are unpacked, into $ROOT/.deps/cgal-data (no dpkg change):
#   building.ply   a 100,000-point scan of a building, ASCII PLY with normals, no cells
# Sourced by ./pointgi setup; idempotent, and quick when the files are in place.
_cgal_dir="$ROOT/.deps/cgal-data"
if [ ! -s "$_cgal_dir/building.ply" ]; then
  log "cgal-data: unpacking building.ply from Debian's libcgal-demo into $_cgal_dir"
  _cgal_tmp="$(mktemp -d)"
  if (cd "$_cgal_tmp" && apt-get download -q libcgal-demo >/dev/null 2>&1) \
      || { apt-get update -qq && (cd "$_cgal_tmp" && apt-get download -q libcgal-demo >/dev/null 2>&1); }; then
    mkdir -p "$_cgal_dir"
    dpkg -x "$_cgal_tmp"/libcgal-demo_*.deb "$_cgal_tmp/x" \
      && tar -xzf "$_cgal_tmp/x/usr/share/doc/libcgal-dev/data.tar.gz" -C "$_cgal_tmp" data/points_3/building.ply \
      && cp "$_cgal_tmp/data/points_3/building.ply" "$_cgal_dir/building.ply" \
      || log "cgal-data: warning: could not unpack building.ply (its tests are skipped)"
    cp "$_cgal_tmp/x/usr/share/doc/libcgal-demo/copyright" "$_cgal_dir/copyright" 2>/dev/null || true
  else
    log "cgal-data: warning: could not download libcgal-demo (the building-scan tests are skipped)"
  fi
  rm -rf "$_cgal_tmp"
fi
unset _cgal_dir _cgal_tmp
