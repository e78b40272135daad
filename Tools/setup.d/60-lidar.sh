# LiDAR (issue 7): laspy + lazrs in the project venv (LAS/LAZ decoding for the
# ParaView reader and `./pointgi render tile.laz`), and PCL for the normal
# estimation filter (Filters/).
#
# PCL route (TOOLCHAIN.md pitfall 1): libpcl-dev depends on libvtk9-dev ->
# python3-vtk9, which conflicts with python3-paraview. The PCL runtime libraries
# do not depend on VTK, so they come from Debian as usual; only libpcl-dev's
# headers are unpacked (apt-get download + dpkg -x, no dpkg database change)
# into $ROOT/.deps/pcl, which Filters/CMakeLists.txt looks at
# (POINTGI_PCL_PREFIX). Without PCL the filter falls back to VTK's
# vtkPCANormalEstimation.
# Sourced by ./pointgi setup; idempotent, and quick when all is in place.

_lidar_debs=(libpcl-common1.13 libpcl-kdtree1.13 libpcl-search1.13 libpcl-octree1.13
  libpcl-features1.13 libpcl-sample-consensus1.13 libpcl-filters1.13
  libeigen3-dev libflann-dev libboost-dev)
_lidar_missing=()
for _p in "${_lidar_debs[@]}"; do
  dpkg-query -W -f='${Status}' "$_p" 2>/dev/null | grep -q "install ok installed" || _lidar_missing+=("$_p")
done
if [ "${#_lidar_missing[@]}" -gt 0 ]; then
  log "lidar: installing ${_lidar_missing[*]}"
  apt_install "${_lidar_missing[@]}" || log "lidar: warning: could not install ${_lidar_missing[*]} (normal estimation falls back to VTK)"
fi

# PCL headers, unpacked from libpcl-dev of the same version as the runtime libraries.
_pcl_version="$(dpkg-query -W -f='${Version}' libpcl-common1.13 2>/dev/null || true)"
_pcl_prefix="$ROOT/.deps/pcl"
if [ -n "$_pcl_version" ] && [ "$(cat "$_pcl_prefix/.version" 2>/dev/null)" != "$_pcl_version" ]; then
  log "lidar: unpacking libpcl-dev $_pcl_version headers into $_pcl_prefix"
  _pcl_tmp="$(mktemp -d)"
  if (cd "$_pcl_tmp" && apt-get download -q "libpcl-dev=$_pcl_version" >/dev/null 2>&1) \
      || { apt-get update -qq && (cd "$_pcl_tmp" && apt-get download -q "libpcl-dev=$_pcl_version" >/dev/null 2>&1); }; then
    rm -rf "$_pcl_prefix" && mkdir -p "$_pcl_prefix"
    dpkg -x "$_pcl_tmp"/libpcl-dev_*.deb "$_pcl_prefix" && printf '%s\n' "$_pcl_version" > "$_pcl_prefix/.version"
  else
    log "lidar: warning: could not download libpcl-dev (normal estimation falls back to VTK)"
  fi
  rm -rf "$_pcl_tmp"
fi

# laspy (LAS 1.0-1.4, point formats 0-10) with the lazrs LAZ backend.
if [ ! -x "$VENV/bin/python" ]; then
  log "lidar: creating the venv $VENV"
  /usr/bin/python3 -m venv --system-site-packages "$VENV"
fi
if ! "$VENV/bin/python" -c 'import laspy, lazrs' >/dev/null 2>&1; then
  log "lidar: pip install laspy lazrs into $VENV"
  "$VENV/bin/python" -m pip install -q "laspy==2.7.0" "lazrs==0.8.2" \
    || log "lidar: warning: pip install laspy lazrs failed (no LAS/LAZ input)"
fi
# COPC test files (Testing/LiDAR/TestLiDARCOPC.py): laspy's own, from its source
# distribution's tests/data (the same laspy 2.7.0), into $ROOT/.deps/laspy-testdata.
_copc_dir="$ROOT/.deps/laspy-testdata"
if [ ! -s "$_copc_dir/simple.copc.laz" ] || [ ! -s "$_copc_dir/simple_with_page.copc.laz" ]; then
  log "lidar: unpacking laspy's COPC test files into $_copc_dir"
  _copc_tmp="$(mktemp -d)"
  if "$VENV/bin/python" -m pip download -q --disable-pip-version-check --no-binary :all: --no-deps \
      -d "$_copc_tmp" "laspy==2.7.0" >/dev/null 2>&1; then
    mkdir -p "$_copc_dir"
    tar -xzf "$_copc_tmp"/laspy-2.7.0.tar.gz -C "$_copc_tmp" \
        laspy-2.7.0/tests/data/simple.copc.laz laspy-2.7.0/tests/data/simple_with_page.copc.laz \
        laspy-2.7.0/LICENSE.txt \
      && cp "$_copc_tmp"/laspy-2.7.0/tests/data/simple*.copc.laz "$_copc_tmp"/laspy-2.7.0/LICENSE.txt "$_copc_dir"/ \
      || log "lidar: warning: could not unpack laspy's COPC test files (PointGI.LiDAR.TestLiDARCOPC is skipped)"
  else
    log "lidar: warning: could not download laspy's source distribution (PointGI.LiDAR.TestLiDARCOPC is skipped)"
  fi
  rm -rf "$_copc_tmp"
fi
unset _lidar_debs _lidar_missing _p _pcl_version _pcl_prefix _pcl_tmp _copc_dir _copc_tmp
