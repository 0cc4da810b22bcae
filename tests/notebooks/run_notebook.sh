#!/bin/sh
# run_notebook.sh NOTEBOOK.ipynb OUTDIR - execute a notebook headless (nbconvert); a failing cell fails the test.
# Exits 77 (ctest: skipped) when Debian's notebook packages are missing (tools/bootstrap installs them).
set -eu
nb=$1
out=$2
py=/usr/bin/python3
if ! "$py" -c "import nbconvert, nbformat, ipykernel, matplotlib, numpy, PIL" 2>/dev/null; then
  echo "skipped: install jupyter-nbconvert python3-nbformat python3-ipykernel python3-matplotlib python3-numpy python3-pil (tools/bootstrap)"
  exit 77
fi
if ! "$py" -c "import growphase" 2>/dev/null; then
  echo "skipped: the Python package growphase is not built (GP_PYTHON; off under GP_SANITIZE)"
  exit 77
fi
mkdir -p "$out/figures"
GP_FIGURE_OUT="$out/figures" exec "$py" -m nbconvert --to notebook --execute \
  --ExecutePreprocessor.timeout=600 --output-dir "$out" "$nb"
