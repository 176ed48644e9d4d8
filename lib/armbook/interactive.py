"""Interactive demos that stay explorable without a kernel.

In JupyterLab a demo is live: sliders drive views that update in place. In the exported HTML
there is no kernel, and a live widget there would be a dead box. So a demo can also record a
*scrubber*: it moves one of its own controls through a list of values, captures its images
and readout at each, and stores the frames in a small self-contained HTML range control
(images as data URIs, a few lines of plain JavaScript, no network).

A :class:`Demo` is displayed as one output that carries both forms: the live widget for a
running notebook, and the scrubbers as ``text/html``, which the HTML export keeps (it drops
the widget view, see :mod:`armbook.export`).

    demo = Demo(box, images=[view.image, plot.image], controls={"x": x_slider}, caption=readout)
    demo.offline("x", np.linspace(0.0, 0.6, 25))   # the one call that gives it a fallback
    demo                                            # last line of the cell: show it
"""

from __future__ import annotations

import base64
import hashlib
import html
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import ipywidgets as widgets
import numpy as np

from armbook.errors import InputValueError
from armbook.language import tr

#: The class of the stored ``<script>`` that holds a demo's inputs (:attr:`Demo.inputs`).
INPUTS_CLASS = "armbook-demo-inputs"

_MIME = {"jpeg": "image/jpeg", "jpg": "image/jpeg", "png": "image/png"}


def data_uri(image: widgets.Image) -> str:
    """The current picture of an ``ipywidgets.Image`` as a ``data:`` URI."""
    mime = _MIME.get(image.format, f"image/{image.format}")
    return f"data:{mime};base64,{base64.b64encode(bytes(image.value)).decode('ascii')}"


def script_safe_json(payload: str) -> str:
    """JSON text that can stand inside a ``<script>`` element and still parse to the same value.

    A browser does not decode HTML entities inside ``<script>``, so escaping with
    ``html.escape`` would hand ``&lt;`` to ``JSON.parse`` as four characters. JSON's own
    ``\\uXXXX`` escapes for ``<``, ``>`` and ``&`` keep ``</script>`` out of the text and decode
    back exactly.
    """
    return payload.replace("&", "\\u0026").replace("<", "\\u003c").replace(">", "\\u003e")


@dataclass
class Scrubber:
    """Pre-rendered frames and a range control that steps through them, as static HTML."""

    title: str
    labels: list[str]
    frames: list[list[str]]  # per frame, one data URI per image
    captions: list[str] = field(default_factory=list)
    start: int = 0

    def html(self) -> str:
        """A self-contained ``<div>`` with the control, the images and a caption."""
        payload = json.dumps({"labels": self.labels, "frames": self.frames, "captions": self.captions})
        uid = "armbook-scrub-" + hashlib.sha1(payload.encode()).hexdigest()[:12]
        k = self.start
        alt = html.escape(tr("{title} (frame {number})", title=self.title, number=k + 1))
        imgs = "".join(
            f'<img class="armbook-frame" src="{src}" alt="{alt}" '
            f'style="max-width:100%;margin-right:6px;vertical-align:top">'
            for src in self.frames[k]
        )
        caption = self.captions[k] if self.captions else ""
        n = len(self.frames)
        note = html.escape(tr("Pre-rendered, works without a kernel: drag the slider to step through {n} frames.", n=n))
        return f"""<div class="armbook-scrubber" id="{uid}" style="border:1px solid #ccc;padding:8px;margin:6px 0;max-width:980px">
<div style="font-weight:bold;margin-bottom:4px">{html.escape(self.title)}</div>
<div style="font-size:90%;color:#555;margin-bottom:4px">{note}</div>
<input type="range" class="armbook-range" min="0" max="{n - 1}" step="1" value="{k}" style="width:420px" aria-label="{html.escape(self.title)}">
<span class="armbook-label" style="margin-left:8px;font-family:monospace">{html.escape(self.labels[k])}</span>
<div class="armbook-images" style="margin-top:6px">{imgs}</div>
<div class="armbook-caption" style="font-family:monospace;font-size:90%;margin-top:4px">{caption}</div>
<script type="application/json" class="armbook-data">{script_safe_json(payload)}</script>
<script>
(function () {{
  var root = document.getElementById("{uid}");
  if (!root || root.dataset.ready) return;
  root.dataset.ready = "1";
  var data = JSON.parse(root.querySelector(".armbook-data").textContent);
  var range = root.querySelector(".armbook-range");
  var label = root.querySelector(".armbook-label");
  var caption = root.querySelector(".armbook-caption");
  var imgs = root.querySelectorAll(".armbook-frame");
  function show(i) {{
    var frame = data.frames[i];
    for (var j = 0; j < imgs.length; j++) imgs[j].src = frame[j];
    label.textContent = data.labels[i];
    if (data.captions.length) caption.innerHTML = data.captions[i];
  }}
  range.addEventListener("input", function () {{ show(parseInt(range.value, 10)); }});
}})();
</script>
</div>"""


class Demo:
    """A live widget plus the kernel-free scrubbers recorded from it.

    ``images`` are the Image widgets whose pictures make a frame; ``controls`` are the
    widgets a scrubber may move, by name; ``caption`` is an optional HTML/Label widget
    whose text is stored with each frame (a live readout, say). ``inputs`` are the demo's
    arguments as plain data (numbers, lists), stored with the scrubbers, so that the HTML book
    can rebuild the demo live where the notebook computed them (:mod:`armbook.live`).
    """

    def __init__(
        self,
        widget: widgets.Widget,
        images: Sequence[widgets.Image],
        controls: Mapping[str, widgets.ValueWidget],
        caption: widgets.ValueWidget | None = None,
        inputs: Mapping[str, object] | None = None,
    ) -> None:
        self.widget = widget
        self.images = list(images)
        self.controls = dict(controls)
        self.caption = caption
        self.inputs = dict(inputs or {})
        self.scrubbers: list[Scrubber] = []

    def offline(self, name: str, values: Sequence[float], title: str | None = None,
                hold: Mapping[str, float] | None = None) -> "Demo":
        """Record a scrubber that moves control ``name`` through ``values``; returns self.

        Each value is set on the live control (so the demo's own update code draws the
        frame), the images and caption are captured, and the control is put back.
        ``hold`` sets other controls to fixed values for the recording (and restores them).
        """
        hold = dict(hold or {})
        for key in [name, *hold]:
            if key not in self.controls:
                raise KeyError(f"this demo has no control {key!r}; its controls are: {', '.join(self.controls)}")
        values = list(np.asarray(values, dtype=float).ravel())
        if not values or not all(np.isfinite(values)):
            raise InputValueError("offline() needs a non-empty list of finite values")
        control = self.controls[name]
        lo, hi = getattr(control, "min", -np.inf), getattr(control, "max", np.inf)
        if isinstance(control, widgets.FloatLogSlider):  # its min and max are exponents of its base
            lo, hi = control.base ** lo, control.base ** hi
        outside = [v for v in values if v < lo or v > hi]
        if outside:
            raise InputValueError(f"values {outside[:3]} lie outside control {name!r}'s range [{lo}, {hi}]")
        fmt = getattr(control, "readout_format", ".3g")
        description = control.description or name
        original = control.value
        held = {key: self.controls[key].value for key in hold}
        labels, frames, captions = [], [], []
        try:
            for key, v in hold.items():
                self.controls[key].value = v
            for v in values:
                control.value = v
                labels.append(f"{description} = {control.value:{fmt}}")
                frames.append([data_uri(img) for img in self.images])
                if self.caption is not None:
                    captions.append(str(self.caption.value))
        finally:
            control.value = original
            for key, v in held.items():
                self.controls[key].value = v
        start = int(np.argmin([abs(v - original) for v in values]))
        self.scrubbers.append(Scrubber(title or tr("Offline demo: {description}", description=description), labels, frames, captions, start))
        return self

    def offline_html(self) -> str:
        """All recorded scrubbers as one HTML fragment (and the demo's inputs, where it has them)."""
        inputs = ([f'<script type="application/json" class="{INPUTS_CLASS}">'
                   + json.dumps(self.inputs).replace("</", "<\\/") + "</script>"] if self.inputs else [])
        return "\n".join([s.html() for s in self.scrubbers] + inputs)

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        if isinstance(bundle, tuple):  # (data, metadata)
            bundle = bundle[0]
        bundle = dict(bundle)
        if self.scrubbers:
            bundle["text/html"] = self.offline_html()
        return bundle
