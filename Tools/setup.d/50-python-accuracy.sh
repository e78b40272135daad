# Set-up hook (sourced by ./pointgi setup): the accuracy tools (issue 5).
# - Debian libllvm19 for Mitsuba's llvm_ad_rgb variant (Dr.Jit crashes with LLVM 15).
# - The project venv ($VENV, made with Debian's python3 and --system-site-packages
#   so that Debian's numpy/scipy/matplotlib are shared) with the packages below.
# Idempotent: does nothing (and costs well under a second) when all is in place.
# numpy is held at Debian's version (constraint) so that Debian's scipy and
# ParaView's Python modules keep working inside the venv.

_pgi_acc_llvm=/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1
if [ ! -e "$_pgi_acc_llvm" ]; then
  log "accuracy: installing libllvm19 (for Mitsuba's llvm_ad_rgb variant)"
  apt_install libllvm19 || log "accuracy: warning: libllvm19 not installed; Mitsuba falls back to scalar_rgb"
fi

if [ ! -x "$VENV/bin/python" ]; then
  log "accuracy: creating the venv $VENV"
  /usr/bin/python3 -m venv --system-site-packages "$VENV"
fi

# Pinned versions (verified together here: Debian 12, Python 3.11, Debian numpy 1.24.2, scipy 1.10.1).
_pgi_acc_reqs=(
  "mitsuba==3.9.1"
  "drjit==1.5.0"
  "OpenEXR==3.3.5"
  "flip-evaluator==1.7"
  "scikit-image==0.24.0"
  "pytest==8.3.5"
)
# Import names checked first, to stay fast when everything is there.
if ! "$VENV/bin/python" - <<'EOF' 2>/dev/null
import importlib.metadata as md, sys
want = {"mitsuba": "3.9.1", "drjit": "1.5.0", "OpenEXR": "3.3.5", "flip-evaluator": "1.7",
        "scikit-image": "0.24.0", "pytest": "8.3.5"}
for name, ver in want.items():
    try:
        if md.version(name) != ver:
            sys.exit(1)
    except md.PackageNotFoundError:
        sys.exit(1)
EOF
then
  log "accuracy: pip-installing ${_pgi_acc_reqs[*]} into $VENV"
  _pgi_acc_np="$(/usr/bin/python3 -c 'import numpy; print(numpy.__version__)' 2>/dev/null || true)"
  _pgi_acc_cons="$(mktemp)"
  [ -n "$_pgi_acc_np" ] && echo "numpy==$_pgi_acc_np" >"$_pgi_acc_cons"
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check -c "$_pgi_acc_cons" "${_pgi_acc_reqs[@]}"
  rm -f "$_pgi_acc_cons"
fi
unset _pgi_acc_llvm _pgi_acc_reqs _pgi_acc_np _pgi_acc_cons
