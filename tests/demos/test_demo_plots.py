"""Figures, static and live: text a reader can read at the size the figure is shown."""

from armbook.plots import MIN_TEXT_PX
from matplotlib.text import Text


def smallest_text_px(figure) -> float:
    sizes = [t.get_fontsize() * figure.dpi / 72 for t in figure.findobj(Text)]
    return min(sizes)


def test_every_live_demo_figure_has_legible_text(monkeypatch):
    from armbook import plots
    from armbook.demos.fk import two_link_fk
    from armbook.demos.ik import follow_target
    from armbook.demos.jacobian import planar_jacobian_demo
    from armbook.demos.redundancy import self_motion_explorer
    from armbook.demos.singularity import arm6_singularity_explorer, sweep_explorer
    from armbook.demos.workspace import annulus_explorer, mujoco_tip_trace

    made = []
    original = plots.FigureView.__init__

    def record(self, *args, **kwargs):
        original(self, *args, **kwargs)
        made.append(self)

    monkeypatch.setattr(plots.FigureView, "__init__", record)
    builders = {"fk": two_link_fk, "annulus": annulus_explorer, "trace": mujoco_tip_trace,
                "jacobian": planar_jacobian_demo, "sweep": lambda: sweep_explorer(n_grid=20),
                "wrist": lambda: arm6_singularity_explorer("wrist"), "ik": follow_target,
                "self-motion": self_motion_explorer}
    for name, build in builders.items():
        before = len(made)
        build()
        assert len(made) > before, f"{name} made no figure"
        for view in made[before:]:
            assert smallest_text_px(view.figure) >= MIN_TEXT_PX - 1e-9, name


def test_static_figures_are_made_legible_when_shown():
    from armbook.plots import StaticFigure
    from matplotlib.figure import Figure

    fig = Figure(figsize=(3, 2), dpi=80)
    ax = fig.add_subplot()
    ax.plot([0, 1], label="a line")
    ax.legend(fontsize=6)
    ax.set_title("tiny", fontsize=5)
    assert smallest_text_px(fig) < MIN_TEXT_PX
    StaticFigure(fig, "tiny").png()
    assert smallest_text_px(fig) >= MIN_TEXT_PX - 1e-9
