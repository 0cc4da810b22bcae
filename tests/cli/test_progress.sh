#!/usr/bin/env bash
# test_progress.sh - the progress line goes to stderr only when stderr is a terminal, never to stdout.
#   Not a terminal (files, pipes): stderr holds no progress line (no '\r', no "simulate:" / "sweep:").
#   A terminal (util-linux `script` gives the command a pseudo-terminal; the check is skipped, exit 77, if
#   `script` is absent): the line appears, rewritten with '\r', and is cleared at the end; stdout (--json
#   redirected to a file) is the same JSON as without a terminal.
# $GROWPHASE_PROGRESS_DELAY=0 drops the 0.3 s before the first drawing, so that a short run draws too (no
# timing in the test).   usage: test_progress.sh path/to/growphase
set -u
gp=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL $1"; fail=$((fail+1)); fi; }
export GROWPHASE_PROGRESS_DELAY=0
sim=(simulate S1 --t-end 20 --scheme accurate --tol 1e-4)

# ---- not a terminal ----
"$gp" "${sim[@]}" --json >"$tmp/plain.json" 2>"$tmp/plain.err"
ok "simulate: exit 0 without a terminal" '[ $? -eq 0 ]'
ok "simulate: no progress on a file's stderr" '! grep -q "simulate:" "$tmp/plain.err" && ! grep -q $'"'"'\r'"'"' "$tmp/plain.err"'
"$gp" "${sim[@]}" 2>&1 >/dev/null | cat >"$tmp/pipe.err"
ok "simulate: no progress on a pipe" '! grep -q $'"'"'\r'"'"' "$tmp/pipe.err"'
"$gp" sweep imposed-determinate --vary sigma_b=0.1:0.5:50 --quantity steady --out "$tmp/s.csv" 2>"$tmp/sweep.err"
ok "sweep: no progress on a file's stderr" '! grep -q "sweep:" "$tmp/sweep.err" && ! grep -q $'"'"'\r'"'"' "$tmp/sweep.err"'

# ---- a terminal ----
if ! command -v script >/dev/null 2>&1; then
  echo "$pass passed, $fail failed; SKIP: no util-linux script for the terminal checks"
  [ $fail -eq 0 ] || exit 1
  exit 77
fi
# script -q -e: the command on a pseudo-terminal, its exit status returned; what it wrote to the terminal
# (stderr: stdout goes to a file) is in the typescript file.
script -qec "$(printf '%q ' "$gp" "${sim[@]}") --json >$tmp/tty.json" "$tmp/tty.log" >/dev/null 2>&1
ok "simulate on a terminal: exit 0" '[ $? -eq 0 ]'
ok "simulate on a terminal: the progress line appears, with the mesh level and t" \
  'grep -q "simulate: accurate level [0-9]* (dx [0-9.e-]*), t = [0-9.e-]* of 20" "$tmp/tty.log"'
ok "simulate on a terminal: rewritten with \\r" '[ "$(tr -cd "\r" <"$tmp/tty.log" | wc -c)" -ge 2 ]'
# the last thing drawn is the clearing: \r, blanks, \r (then the shell's newline, if any)
ok "simulate on a terminal: the line is cleared at the end" \
  "tr -d '\n' <'$tmp/tty.log' | sed 's/Script done.*//' | grep -q \$'\r *\r\$'"
ok "simulate on a terminal: stdout is the same JSON as without one" \
  '/usr/bin/python3 -c "import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); [(d.pop(\"seconds\",None), d[\"outputs\"].pop(\"seconds\",None)) for d in (a,b)]; sys.exit(a!=b)" "$tmp/plain.json" "$tmp/tty.json"'
script -qec "$(printf '%q ' "$gp" sweep imposed-determinate --vary sigma_b=0.1:0.5:50 --quantity steady --out "$tmp/s2.csv")" "$tmp/sweep.log" >/dev/null 2>&1
ok "sweep on a terminal: points done of n" 'grep -q "sweep: [0-9]* of 50 points" "$tmp/sweep.log"'
ok "sweep on a terminal: the same file" 'cmp -s "$tmp/s.csv" "$tmp/s2.csv"'
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
