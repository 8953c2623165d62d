"""A tour of suregrasp from Python: run it as a script (``python tour.py [OUTDIR]``) or cell by
cell in a notebook (each ``# %%`` starts a cell). It makes Brost's triangle, plans it under the
uncertainty of his Figure 3, saves the squeeze-grasp picture the CLI's ``demo`` draws, answers
a query, draws three diagrams with matplotlib and, when the physics engine is built in, runs
the recommended squeeze in it."""

# %% The part: the triangle of Brost's figures, from a numpy array.
import pathlib
import sys

import numpy as np

import suregrasp

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "suregrasp-tour")
out.mkdir(parents=True, exist_ok=True)
triangle = suregrasp.Part(np.array([[0, 0], [10, 0], [3, 2.5]]), cof=(2.6, 1.0), mu=0.25, name="triangle")
print(triangle)
print("edges:", ", ".join(f"{e} (input {e.input[0]}-{e.input[1]}, xi {e.xi:.2f})" for e in triangle.edges))

# %% The plan under Figure 3's uncertainty: friction anywhere in [0.15, 0.35], the gripper
# +-5 degrees, the part +-50 degrees, the motion direction +-5 degrees.
analysis = triangle.analyse(mu=(0.15, 0.35), phi=5, ori=50, delta=5)
plan = analysis.plan()
print(plan)

# %% The guaranteed squeeze-grasp diagram (Figure 3): its picture, and its regions as numpy.
squeeze = plan.diagram("squeeze-grasp")
svg = out / "triangle-figure3-squeeze-grasp.svg"
svg.write_text(squeeze.to_svg())
print(f"wrote {svg}")
for region in squeeze.regions:
    shapes = [p.shape for p in region.polygons]
    print(f"  {region.label}: final phi {region.final_phi:.1f}, {region.area_deg2:.0f} deg^2, polygons {shapes}")

# %% What does the best squeeze do, and how much error does it absorb?
best = plan.candidates("squeeze-grasp")[0]
answer = analysis.query(best.phi, best.delta, best.motion)
print(f"squeeze at phi {best.phi:.2f}, delta {best.delta:.2f}: guaranteed {answer.guaranteed}, "
      f"ends {answer.outcome.plane1} on finger 1 and {answer.outcome.plane2} on finger 2, "
      f"{answer.margin_deg:.2f} deg beyond the bounds (tolerates +-{best.tolerated.delta:.2f} in delta, "
      f"+-{best.tolerated.phi:.2f} in phi)")
print("one move off by 60 degrees:", analysis.query(best.phi + 60, best.delta, "squeeze").guaranteed)

# %% Pictures in matplotlib (a notebook shows them inline; here the Agg backend writes a PNG).
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

nominal = triangle.analyse()
fig, axes = plt.subplots(1, 3, figsize=(13, 8))
suregrasp.plot(nominal.diagram("push-stability"), ax=axes[0])
suregrasp.plot(nominal.diagram("squeeze-grasp"), ax=axes[1])
suregrasp.plot(squeeze, ax=axes[2])
axes[2].set_title("triangle: squeeze-grasp, Figure 3")
png = out / "triangle-diagrams.png"
fig.savefig(png, dpi=72)
print(f"wrote {png}")

# %% The plan as the CLI's JSON.
(out / "triangle-figure3-plan.json").write_text(plan.to_json())
print("recommended:", plan.to_dict()["recommended"]["why"])

# %% The recommended squeeze in the physics engine (rapier), when built in.
if suregrasp.HAS_SIM:
    run = suregrasp.simulate(triangle, best.motion, best.phi, best.delta)
    print(f"simulated: {run['simulated']} ({run['state']}), agrees with the prediction: {run['agrees']}")
