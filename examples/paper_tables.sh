#!/usr/bin/env bash
# The paper's ablations, each cross-validated over a whole split: the loss combinations of
# Table 3 (Adv., Adv.+skl, Adv.+skl+con, Adv.+skl+con+L1, L1 alone), the generator variants
# of Fig. 4 (seq2seq, part, part+attention) and the dual discriminator without D_m (Table 4),
# in the paper's own mode (--paper: no start state). Writes OUT/<variant>/ (crossval's
# folders and report) and OUT/tables.md, mean +- std over the split's units.
#
#   examples/paper_tables.sh [SBU_DIR] [OUT]
#
# EPOCHS (100), PRESET (sbu), SPLIT (folds, or loso as the paper), ONLY (units, e.g. "1 2"),
# CLASSIFIER_EPOCHS (40) change the run; without SBU_DIR it runs on the synthetic default.
# A real run (5 folds, 100 epochs, 8 distinct variants) takes about 2.5 hours on 2 CPU cores;
# an interrupted run resumes where it stopped.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reactgan=${REACTGAN:-$here/build/bin/reactgan}
[ -x "$reactgan" ] || { echo "build reactgan first: ./run.sh test (or scripts/setup.sh)" >&2; exit 1; }
data=${1:-}
out=${2:-paper-tables}
source_options=()
if [ -n "$data" ]; then
  [ -d "$data" ] || { echo "$data: no SBU copy there" >&2; exit 1; }
  source_options=(--data "$data")
else
  source_options=(--per-class 1)
fi
only=()
[ -n "${ONLY:-}" ] && only=(--only $ONLY)

variants=(
  "adv|Table 3: Adv.|--losses adv,dm"
  "adv_skl|Table 3: Adv.+skl|--losses adv,dm,skl"
  "adv_skl_con|Table 3: Adv.+skl+con|--losses adv,dm,skl,con"
  "all|Table 3: Adv.+skl+con+L1 (the paper's)|--losses adv,dm,skl,con,l1"
  "l1|Table 3: L1 alone|--losses l1"
  "seq2seq|Fig. 4: seq2seq generator|--generator seq2seq"
  "part|Fig. 4: part generator (no attention)|--generator part"
  # The paper's generator with its full loss is Table 3's "all": crossval finds those folds
  # done and trains nothing again.
  "all|Fig. 4: part + attention (the paper's)|--generator part_attentive"
  "no_dm|Table 4: without D_m|--no-dm"
)
mkdir -p "$out"
for variant in "${variants[@]}"; do
  IFS='|' read -r name label options <<<"$variant"
  echo "== $label: $options"
  # shellcheck disable=SC2086  # options are words on purpose
  "$reactgan" crossval "${source_options[@]}" --split "${SPLIT:-folds}" "${only[@]}" --paper \
    --preset "${PRESET:-sbu}" --epochs "${EPOCHS:-100}" \
    --classifier-epochs "${CLASSIFIER_EPOCHS:-40}" $options --out "$out/$name"
done
python3 - "$out" "${variants[@]}" <<'PY'
import json, sys
out, variants = sys.argv[1], sys.argv[2:]
lines = ["| variant | options | folds | AFD | AFD \"still\" | AFD nearest neighbour | accuracy |",
         "|---|---|---|---|---|---|---|"]
for variant in variants:
    name, label, options = variant.split("|")
    report = json.load(open(f"{out}/{name}/report.json"))
    m, s = report["mean"], report["std"]
    cell = lambda k, f: (f + " +- " + f) % (m[k], s[k])
    lines.append(f"| {label} | `{options}` | {len(report['folds'])} | {cell('afd', '%.4f')} | "
                 f"{cell('afd_still', '%.4f')} | {cell('afd_nn', '%.4f')} | {cell('accuracy', '%.3f')} |")
open(f"{out}/tables.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
print(f"tables: {out}/tables.md")
PY
