"""A notebook's worth of privmap from Python: the manipulation_3 case study, labelled, two
privacy weights compared, and a figure.

    PYTHONPATH=build/python /usr/bin/python3 docs/examples/notebook.py [-o OUT] [--roadmap R]

Cells are separated by `# %%` (Jupyter, VS Code and Spyder run them one by one). Without
--roadmap the paper's roadmap of manipulation_3 (arm_torso, 4000 vertices, seed 1: what
`privmap run experiments/paper.yaml` builds) is built once and kept in OUT, so a second run
loads it. Headless-safe: matplotlib draws with the Agg backend unless MPLBACKEND says otherwise.
"""

# %% Setup
import argparse
import os
from pathlib import Path

import matplotlib

if "MPLBACKEND" not in os.environ:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

import privmap

REPOSITORY = Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("-o", "--output", type=Path, default=Path("notebook_out"))
parser.add_argument("--roadmap", type=Path, help="a roadmap file of manipulation_3 to load")
parser.add_argument("--vertices", type=int, default=4000, help="vertices when building it")
parser.add_argument("--queries", type=int, default=100)
args = parser.parse_args()
args.output.mkdir(parents=True, exist_ok=True)

# %% The scene and its roadmap
scene = privmap.Scene.load(REPOSITORY / "scenes" / "manipulation_3.yaml")
print("privacy regions:", [r["name"] for r in scene.regions])
roadmap_file = args.roadmap or args.output / f"manipulation_3_{args.vertices}.roadmap"
if roadmap_file.exists():
    roadmap = privmap.Roadmap.load(roadmap_file)
else:
    roadmap = privmap.build_roadmap(scene, "arm_torso", vertices=args.vertices, seed=1)
    roadmap.save(roadmap_file)
print(roadmap)

# %% Label every edge (the one expensive pass: rays with occlusion)
labels = privmap.label(scene, roadmap, model="rays", occlusion=True)
edges = pd.DataFrame(labels.table())
seen_share = edges["violation"].sum() / edges["length"].sum()
print(f"{len(edges)} edges, {seen_share:.1%} of the roadmap's length in view")
print(edges[[c for c in edges.columns if c.startswith("seen:")]].sum().rename("seen length"))

# %% Two weights on the same queries: privacy-preserving (w = 5) against a double agent (w = -5)
sweep = privmap.sweep(scene, roadmap, labels, weights=[5, -5], queries=args.queries, seed=1)
runs = pd.DataFrame(sweep.runs)
solved = runs[runs["solved"]]
table = solved.groupby("weight")[["violation_fraction", "length", "length_ratio"]].mean()
print(table.round(4).to_string())

# %% Per query: how much more the double agent sees, and what it pays in length
paired = solved.pivot(index="query", columns="weight", values=["violation_fraction", "length"])
fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.6))
left.hist([paired["violation_fraction"][5.0], paired["violation_fraction"][-5.0]], bins=20,
          label=["w = 5 (preserving)", "w = -5 (violating)"])
left.set_xlabel("violation fraction of the path")
left.set_ylabel("queries")
left.legend()
right.scatter(paired["length"][5.0], paired["length"][-5.0], s=10)
top = max(paired["length"].max())
right.plot([0, top], [0, top], color="grey", linewidth=0.8)
right.set_xlabel("path length at w = 5")
right.set_ylabel("path length at w = -5")
fig.suptitle("manipulation_3: the same queries at two privacy weights")
fig.tight_layout()
figure = args.output / "two_weights.png"
fig.savefig(figure, dpi=120)
print("figure ->", figure)
