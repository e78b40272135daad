# The reference for the sun's position (Testing/Python/check_solar_position.py):
# pvlib's NREL SPA (pvlib/spa.py needs only numpy; the test loads that file
# without importing the pvlib package, so pvlib's own dependencies, pandas and
# scipy, are not installed). The renderer itself uses libnova (Debian
# libnova-dev, in the base package list of ./pointgi).
# Sourced by ./pointgi setup; idempotent, and quick when all is in place.
if [ -x "$VENV/bin/python" ] && ! "$VENV/bin/python" -c 'import importlib.util as u, os; s = u.find_spec("pvlib"); assert s and os.path.exists(os.path.join(os.path.dirname(s.origin), "spa.py"))' >/dev/null 2>&1; then
  log "solar: pip install pvlib (SPA reference, no dependencies) into $VENV"
  "$VENV/bin/python" -m pip install -q --no-deps "pvlib==0.16.1" \
    || log "solar: warning: pip install pvlib failed (PointGI.CLI.SolarPosition is skipped)"
fi
