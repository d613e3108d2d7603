#!/usr/bin/env bash
# Which torch build trains faster on this CPU: the CPU-profile training rate under two
# virtual environments, alternated (A B A B) in one run so the machine's drifting speed
# hits both alike.
#   bash benchmarks/torch_builds.sh VENV_A VENV_B [STEPS]
set -euo pipefail
a=$1; b=$2; steps=${3:-1500}
cd "$(dirname "$0")/.."
for round in 1 2; do
  for venv in "$a" "$b"; do
    echo "round $round, $venv: $("$venv/bin/python" -c 'import torch; print(torch.__version__)')"
    "$venv/bin/python" benchmarks/training.py --profiles cpu --steps "$steps" | tail -1
  done
done
