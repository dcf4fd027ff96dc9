# The result sets of docs/results/, one per paper table, and the validation set.
# `rhtamp bench plan docs/results/plan.yaml --set NAME` (or `make results SET=NAME`)
# runs a set into docs/results/NAME.jsonl (resumable) and writes NAME.md beside it;
# every record of a set comes from one commit, which its report names
# (docs/decisions/0023-results-on-one-commit.md). Options are `rhtamp bench`'s.
sets:
  static:
    title: "Clutter Table, static environment (the paper's Table 2)"
    grids:
      - scenarios: ["clutter_table/*/problem_*"]
        robots: [panda, ur5]
        modes: [2, 4, 6, 8, inf]
  changing_clutter:
    title: "Clutter Table, changing environment, P = 0.2 (the paper's Tables 3 and 4)"
    grids:
      - scenarios: ["clutter_table/*/problem_*"]
        robots: [panda, ur5]
        modes: [baseline, 2, 4, 6, 8, inf]
        move_prob: 0.2
  changing_non_monotonic:
    title: "Non-Monotonic, changing environment, P = 0.1 (the paper's Table 5)"
    grids:
      - scenarios: ["non_monotonic/*_cylinders"]
        robots: [panda, ur5]
        modes: [baseline, 2, 4, 6, 8, inf]
        move_prob: 0.1
        trials: 5
  changing_sort_clutter:
    title: "Sort Clutter, changing environment, P = 0.2, docking error 2 cm (the paper's Tables 6 and 7)"
    # P and the docking error are the scenes' own (move_prob, base_dock_noise); one grid
    # per size so the smaller rows finish first.
    grids:
      - {scenarios: ["sort_clutter/4_cylinders"], robots: [husky_ur5], modes: [baseline, 2, 4, 6, 8, inf], trials: 15}
      - {scenarios: ["sort_clutter/8_cylinders"], robots: [husky_ur5], modes: [baseline, 2, 4, 6, 8, inf], trials: 15}
      - {scenarios: ["sort_clutter/12_cylinders"], robots: [husky_ur5], modes: [baseline, 2, 4, 6, 8, inf], trials: 15}
  validation:
    title: "Validation: 35 generated Clutter Table instances (sizes 20-50), h = 4"
    # scenarios/validation/ was made once with
    # `python -m clients.scenario_tools generate-set --sizes 20,25,30,35,40,45,50
    #  --per-size 5 --seed 20261220 --out scenarios/validation` and is never tuned on.
    grids:
      - {scenarios: ["validation/*/problem_*"], robots: [panda], modes: [4]}
      - {scenarios: ["validation/*/problem_*"], robots: [ur5], modes: [4]}
      - {scenarios: ["validation/*/problem_*"], robots: [panda], modes: [4], move_prob: 0.2}
      - {scenarios: ["validation/*/problem_*"], robots: [ur5], modes: [4], move_prob: 0.2}
