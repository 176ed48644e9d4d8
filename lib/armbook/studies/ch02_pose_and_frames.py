"""Chapter 2's setting: the pick task the chapter's frames are about.

The tool hovers over a block on the floor. The block's pick point is given in the *base*
frame, so that it moves with the base; the hover pose is the model's "hover" keyframe.
"""

from __future__ import annotations

#: The chapter's pick point in the base frame (m): the block's centre, 0.02 m above the floor.
PICK_POS_BASE = (-0.18, -0.30, 0.02)

#: The keyframe of models/arm6.xml with the tool pointing straight down, about 0.31 m above the pick point.
HOVER_KEYFRAME = "hover"
