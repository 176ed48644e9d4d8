"""What the live views of the HTML book say, in the reader's language (see :mod:`armbook.live`).

The page script (``web/src/live.js``) writes no words of its own: every sentence it shows comes
from :func:`page_text`, which the spec of each live view carries, translated when the book is
built; ``{name}`` in a sentence is filled in by the page.
"""

from __future__ import annotations

from armbook.language import N_, tr

#: Demos whose scrubbers stay the only form in the book, and why.
PRE_RENDERED = {
    "two_link_fk": N_("a matplotlib drawing of the trigonometry, not a MuJoCo view"),
    "annulus_explorer": N_("a plot of the 2-link workspace, not a MuJoCo view"),
    "slice_explorer": N_("density plots of a million sampled configurations, not a MuJoCo view"),
    "planar_jacobian_demo": N_("a plot of the planar arm and its ellipse, not a MuJoCo view"),
    "sweep_explorer": N_("plots of a numeric sweep (ε, λ), not a MuJoCo view"),
    "pick_place_panel": N_("a pick and place planned and run on physics in Python; the frames replay the recorded run"),
}

#: What a demo call whose arguments are computed in the notebook gets instead of a live view.
COMPUTED_ARGUMENTS = N_("its arguments ({names}) are computed in the notebook, and the book is built without running it")

#: The singularity views' names, for their titles.
SINGULARITY_KINDS = {"wrist": N_("wrist"), "shoulder": N_("shoulder"), "boundary": N_("boundary"), "elbow": N_("elbow")}


def page_text() -> dict[str, str]:
    """What the page script writes, in the reader's language; ``{name}`` is filled in by the page."""
    return {
        "live": tr("Live: MuJoCo {{version}} runs this view in your browser; move the sliders. "
                   "The pre-rendered frames recorded in JupyterLab are folded below."),
        "no_mujoco": tr("Pre-rendered: MuJoCo could not start in this browser ({{error}})."),
        "no_view": tr("Pre-rendered: the live view could not start ({{error}}); the frames below were recorded in JupyterLab."),
        "no_script": tr("Pre-rendered: the live-view script is missing from this copy of the book; "
                        "the frames below were recorded in JupyterLab."),
        "reached": tr("reached"),
        "not_reached": tr("NOT reached"),
        "ik": tr("target ({{target}}) m · {{iterations}} iterations · residual {{residual}} mm ({{reason}})"),
        "converged": tr("converged"),
        "stalled": tr("stalled"),
        "max_iter": tr("max_iter"),
        "drag": tr("drag in the picture to move the target (in the picture's plane)"),
        "drift": tr("tip drift from the held point (MuJoCo in this page): {{drift}} m"),
        "TCP": "TCP",
        "Tip": tr("Tip"),
        "frame": tr("{{point}} (site {{site}}) in the world frame"),
        "position": tr("position p = ({{p}}) m"),
        "quaternion": tr("quaternion (w, x, y, z) = ({{quat}})"),
        "rotation": tr("rotation matrix R = [{{R}}]"),
        "smallest": tr("smallest: J_pos {{pos}}, 6x{{n}} {{six}}"),
        "near_singular": tr(" &larr; (near) singular"),
        "pick_base": tr("pick in base: {{p}} (fixed)"),
        "pick_world": tr("pick in world: {{p}}"),
        "tcp_base": tr("TCP in base: {{p}}"),
        "tcp_world": tr("TCP in world: {{p}}"),
        "solution": tr("solution {{k}} of {{n}}: {{name}}"),
        "target_distance": tr("TCP from the target (MuJoCo in this page): {{d}} m"),
    }
