#!/usr/bin/env bash
# report_browser.sh GAMES VISION ILP SRC WORK
# `vision report` in a real browser: a small Hanoi recording is rendered, extracted, learned,
# checked and played; its report is opened in headless Chromium, which saves a screenshot
# and the page as it parsed it. The page must log nothing to the console (it has no script,
# so any message is an error: a resource that failed, a parse problem), fetch nothing (every
# src and href is inline data or an anchor), show one picture per state of states.json and
# every rule of the theory, and every warning of states.json (one frame is truncated on
# purpose: it must be listed under its kind and marked on the timeline, each linked to the
# other). Bad input to the CLI is checked first. Exits 77 (ctest's
# SKIP_RETURN_CODE) where Chromium is missing.
set -u -o pipefail
games=$1 vision=$2 ilp=$3 src=$4 work=$5
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 2
kb=$src/kb/games.pl

"$games" render hanoi --disks 3 --width 320 --height 240 --pace 3 --seed 1 --out "$work/rec" --quiet ||
  fail "games render"
# A truncated frame: skipped with a warning, which the report must show.
head -c 2000 "$work/rec/frame_000010.pcd" > "$work/cut.pcd" && mv "$work/cut.pcd" "$work/rec/frame_000010.pcd" ||
  fail "truncating a frame"
"$vision" extract "$work/rec" -o "$work/obs" -q || fail "vision extract"
"$ilp" learn "$kb" "$work/obs/clauses.json" -o "$work/theory.pl" -q || fail "ilp learn"
use="--use on/2 --use fromto/5"
# shellcheck disable=SC2086
"$games" check hanoi "$work/theory.pl" --disks 3 --obs "$work/obs" --kb "$kb" $use --json > "$work/check.json" ||
  fail "games check"
# shellcheck disable=SC2086
"$games" play hanoi "$work/theory.pl" --disks 3 --obs "$work/obs" --kb "$kb" $use --json > "$work/play.json"
[ $? -le 2 ] || fail "games play"  # 2: not solved with these rules, which the report shows
"$vision" report "$work/obs" -o "$work/report.html" --recording "$work/rec" --theory "$work/theory.pl" --kb "$kb" \
  --check "$work/check.json" --play "$work/play.json" || fail "vision report"

# Bad input through the CLI: exit 1, the file (and line:column) named, no report written.
printf '{"game": "hanoi",\n  "tp": }\n' > "$work/bad.json"
"$vision" report "$work/obs" -o "$work/bad.html" --check "$work/bad.json" 2> "$work/bad.log"
[ $? = 1 ] || fail "vision report on a malformed check file does not exit 1"
grep -q "^$work/bad.json:2:9: error: not JSON" "$work/bad.log" || fail "the error does not name bad.json:2:9: $(cat "$work/bad.log")"
[ ! -e "$work/bad.html" ] || fail "a report was written from bad input"
"$vision" report "$work/none" -o "$work/bad.html" 2> "$work/bad.log"
[ $? = 1 ] && grep -q "$work/none" "$work/bad.log" || fail "a missing folder is not named: $(cat "$work/bad.log")"

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: Chromium is not installed (scripts/deps.sh installs Debian's chromium package)"
  exit 77
fi
# Chromium: no sandbox (ctest may run as root), no GPU, every host unresolvable (a page that
# fetched anything would fail to load it and say so on the console).
run_browser() {  # run_browser LOG ARGS... URL
  local log=$1
  shift
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$work/profile" \
    --host-resolver-rules="MAP * ~NOTFOUND" --enable-logging=stderr --v=0 "$@" 2> "$log"
}
# The console check itself: a page with a console error must be caught.
printf '<!DOCTYPE html><html><body><script>console.error("report test probe")</script></body></html>' \
  > "$work/probe.html"
run_browser "$work/probe.log" --dump-dom "file://$work/probe.html" > /dev/null || fail "chromium on the probe page"
grep -q 'CONSOLE.*report test probe' "$work/probe.log" || fail "chromium's console log is not seen: $(tail -n 5 "$work/probe.log")"

run_browser "$work/dom.log" --dump-dom "file://$work/report.html" > "$work/dom.html" || fail "chromium --dump-dom"
run_browser "$work/shot.log" --window-size=1200,2400 --screenshot="$work/report.png" "file://$work/report.html" \
  > /dev/null || fail "chromium --screenshot"
if grep -h 'CONSOLE' "$work/dom.log" "$work/shot.log"; then fail "the report logged to the console"; fi
[ -s "$work/report.png" ] || fail "no screenshot"
[ "$(head -c 8 "$work/report.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "the screenshot is no PNG"

python3 - "$work" <<'EOF' || exit 1
import html, json, re, sys
work = sys.argv[1]
dom = open(f"{work}/dom.html", encoding="utf-8").read()
states = json.load(open(f"{work}/obs/states.json"))["states"]
pictures = len(re.findall(r'<svg[^>]*class="state-picture"', dom))
images = len(re.findall(r'<image[^>]*href="data:image/png;base64,', dom))
print(f"{len(states)} states in states.json, {pictures} state pictures, {images} inline PNG images")
ok = pictures == len(states) and images == len(states) and len(states) > 0
for m in re.finditer(r'\s(?:src|href)="([^"]*)"', dom):
    if not (m.group(1).startswith("data:") or m.group(1).startswith("#")):
        print(f"FAIL: the page refers to {m.group(1)[:80]}")
        ok = False
shown = [html.unescape(c) for c in re.findall(r'<pre class="clause">(.*?)</pre>', dom, re.S)]
rules = []
for line in open(f"{work}/theory.pl", encoding="utf-8"):
    if line.strip() and not line.startswith("%"):
        rules.append(line.strip())
print(f"{len(rules)} rules in the theory, {len(shown)} shown")
for r in rules:
    if r not in shown:
        print(f"FAIL: the rule {r} is not shown")
        ok = False
if not rules:
    print("FAIL: the theory has no rules to show")
    ok = False
warnings = json.load(open(f"{work}/obs/states.json"))["warnings"]
text = html.unescape(dom)
kinds = set(re.findall(r'<h3 class="warning-kind" data-kind="([^"]*)"', dom))
print(f"{len(warnings)} warnings in states.json, {len(kinds)} kinds shown")
if not any(w.get("frame") == 10 and w["skipped"] for w in warnings):
    print("FAIL: the truncated frame 10 is not a skipped frame's warning in states.json")
    ok = False
for w in warnings:
    if w["kind"] not in kinds or w["message"] not in text:
        print(f"FAIL: the warning {w['kind']}: {w['message']} is not shown")
        ok = False
    if "frame" in w and w["skipped"]:
        f = w["frame"]
        for need in (f'id="frame-{f}"', f'href="#frame-{f}"', f'id="warning-frame-{f}"', f'href="#warning-frame-{f}"'):
            if need not in dom:
                print(f"FAIL: skipped frame {f}: no {need} (timeline mark and warning linked)")
                ok = False
if not ok:
    print("FAIL: the page does not show what it should")
sys.exit(0 if ok else 1)
EOF
echo "report: $(wc -c < "$work/report.html") bytes, screenshot $work/report.png"
rm -rf "$work/rec" "$work/profile"
echo "PASS"
