#!/usr/bin/env bash
# The report renders in a browser: headless Chromium (Debian `chromium`) opens index.html from disk
# and writes a PNG of the whole page, with no file it fails to load and no script error. The report
# is the reduced study that the study.reduced test wrote.
set -u
command -v chromium >/dev/null || { echo "chromium is not installed (scripts/setup installs it): skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The report run_study.sh wrote (REPORT), copied: this check removes a figure from it.
[ -f "$REPORT/index.html" ] || { echo "FAIL: no study in $REPORT (the study.reduced test writes it)"; exit 1; }
cp -r "$REPORT" "$work/report"
# The flags keep Chromium off the network (this machine has none) and away from the user's profile.
render() {
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars \
    --user-data-dir="$work/profile" --enable-logging=stderr --v=0 --window-size=1200,6000 \
    --screenshot="$1" "file://$work/report/index.html" >"$work/out" 2>"$work/browser"
}
render "$work/page.png"
status=$?
[ "$status" -eq 0 ] || { echo "FAIL: chromium exit $status"; tail -n 5 "$work/browser"; exit 1; }
[ "$(head -c 8 "$work/page.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] ||
  { echo "FAIL: no PNG written"; exit 1; }
size=$(stat -c %s "$work/page.png")
[ "$size" -gt 100000 ] || { echo "FAIL: the page rendered to only $size bytes"; exit 1; }
# The page itself logs nothing; a console line is a script error or a figure it could not load.
if grep -E "CONSOLE|ERR_FILE_NOT_FOUND|Uncaught" "$work/browser"; then
  echo "FAIL: the browser reported errors on the page"
  exit 1
fi
# The check sees a figure that fails to load.
rm "$work/report/figures/settling.svg"
render "$work/broken.png"
grep -q "CONSOLE.*missing figure figures/settling.svg" "$work/browser" ||
  { echo "FAIL: a missing figure went unnoticed"; exit 1; }
echo "rendered index.html to a $size-byte PNG; a missing figure is reported"
