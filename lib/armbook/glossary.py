"""The book's concept map and glossary, as data that can be checked.

Each :class:`Entry` names a term in English and in Chinese, says in one line what it means,
and points to the notebook that teaches it and the armbook object that embodies it (a dotted
path such as ``"armbook.ik.solve_ik"``, or ``"armbook.fk.KinematicChain.fk"`` for a method).

* :data:`CONCEPTS` is the source chapter's concept table (section 4.13): the eleven ideas
  everything else is built on, with what each one is in MuJoCo.
* :data:`GLOSSARY` is the longer list of terms met across the book.
* :func:`markdown_table` renders entries as a Markdown table whose notebook links are relative
  (``08_inverse_kinematics.ipynb``), so that the HTML export rewrites them to its pages.
* :func:`check_entries` verifies every entry: the notebook exists and mentions the term, and
  the armbook object imports. The chapter notebook runs it, and so do the tests, so a renamed
  function or notebook cannot leave a dead link behind.
"""

from __future__ import annotations

import importlib
import json
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from armbook.errors import InputValueError
from armbook.language import N_, language, tr, translated

#: Where the notebooks live (the repository's ``notebooks`` folder).
NOTEBOOKS_DIR = Path(__file__).resolve().parents[2] / "notebooks"

_NOTEBOOK_NAME = re.compile(r"^(\d\d)_[a-z0-9_]+\.ipynb$")


@dataclass(frozen=True)
class Entry:
    """One term: ``term`` (English), ``chinese``, ``meaning`` (one line), ``notebook`` (a file
    name such as ``"06_jacobian.ipynb"``), ``function`` (dotted path of an armbook object),
    ``in_mujoco`` (what it is in MuJoCo, optional) and ``aliases``: other spellings the
    notebook may use for the term (the check looks for the term or any alias).
    """

    term: str
    chinese: str
    meaning: str
    notebook: str
    function: str
    in_mujoco: str = ""
    aliases: tuple[str, ...] = ()

    @property
    def chapter(self) -> int:
        """The chapter number: the two digits the notebook's file name starts with."""
        match = _NOTEBOOK_NAME.match(self.notebook)
        if match is None:
            raise InputValueError(f"{self.term!r}: notebook {self.notebook!r} is not of the form NN_name.ipynb")
        return int(match.group(1))

    def spellings(self) -> list[str]:
        """The strings the teaching notebook may use for this term: the term itself, its parts
        around " / ", the words before and inside a parenthesis, and the aliases."""
        found = []
        for part in [self.term, *self.term.split(" / ")]:
            found.append(part)
            m = re.match(r"^(.*?)\s*\((.*)\)$", part)
            if m:
                found += [m.group(1), m.group(2)]
        found += list(self.aliases)
        return list(dict.fromkeys(s.strip() for s in found if s.strip()))


def _e(term, chinese, meaning, notebook, function, in_mujoco="", aliases=()) -> Entry:
    return Entry(term, chinese, meaning, notebook, function, in_mujoco, tuple(aliases))


#: The concept table of the source chapter (section 4.13), in its order.
CONCEPTS: tuple[Entry, ...] = (
    _e("Link", "连杆", N_("A rigid part of the arm, the 'bone' between two joints."),
       "01_anatomy.ipynb", "armbook.anatomy.body_tree", "`<body>`"),
    _e("Joint", "关节", N_("A connection that lets a link move relative to its parent: a hinge turns, a slide translates."),
       "01_anatomy.ipynb", "armbook.joints.scalar_joints", '`<joint type="hinge">`'),
    _e("Degree of freedom (DOF)", "自由度", N_("One independent way to move; an arm has one per hinge or slide."),
       "01_anatomy.ipynb", "armbook.anatomy.dof_table", "`model.nv`", aliases=("degrees of freedom",)),
    _e("Pose", "位姿", N_("Position plus orientation of a frame, one 4x4 homogeneous transform."),
       "02_pose_and_frames.ipynb", "armbook.frames.Pose", "`data.site_xpos` + `data.site_xmat`"),
    _e("Tool centre point (TCP)", "工具中心点", N_("The point of the tool the task is about, here between the gripper's fingers."),
       "02_pose_and_frames.ipynb", "armbook.frames.site_pose", '`<site name="end_effector">`'),
    _e("Workspace", "工作空间", N_("Every position the tool can reach, set by the link lengths and the joint limits."),
       "04_workspace.ipynb", "armbook.workspace.reach_report", N_("sampled with `mj_kinematics`")),
    _e("Forward kinematics (FK)", "正运动学", N_("From joint values to the tool pose: always exactly one answer."),
       "03_forward_kinematics.ipynb", "armbook.fk.KinematicChain.fk", "`mujoco.mj_kinematics`"),
    _e("Inverse kinematics (IK)", "逆运动学", N_("From a wanted tool pose back to joint values: none, one or many answers."),
       "08_inverse_kinematics.ipynb", "armbook.ik.solve_ik", N_("iterate with `mj_jacSite`")),
    _e("Jacobian", "雅可比矩阵", N_("The matrix J = ∂x/∂q that turns small joint motions into tool motion, Δx ≈ J Δq."),
       "06_jacobian.ipynb", "armbook.jacobian.site_jacobian", "`mujoco.mj_jacSite`"),
    _e("Singularity", "奇异位形", N_("A configuration where the Jacobian loses rank and some tool direction cannot be produced."),
       "07_singularities.ipynb", "armbook.singularity.sigma_min", "σ_min(J) ≈ 0", aliases=("singular configuration",)),
    _e("Redundancy", "冗余", N_("More joints than the task needs, so one task has a whole family of joint solutions."),
       "09_redundancy.ipynb", "armbook.redundancy.degree_of_redundancy", N_("null-space bias")),
)

#: The longer glossary: terms met across the book, in the order of the chapters.
GLOSSARY: tuple[Entry, ...] = (
    _e("Serial chain", "串联链", N_("Links joined one after another, each joint carrying everything after it."),
       "01_anatomy.ipynb", "armbook.fk.KinematicChain", aliases=("kinematic chain",)),
    _e("Hinge / revolute joint", "旋转关节", N_("A joint that turns about an axis; its variable is an angle (rad)."),
       "01_anatomy.ipynb", "armbook.anatomy.joint_table"),
    _e("Slide / prismatic joint", "移动关节", N_("A joint that translates along an axis; its variable is a distance (m)."),
       "01_anatomy.ipynb", "armbook.joints.Joint.unit"),
    _e("Free joint", "自由关节", N_("Six degrees of freedom for a loose body, stored as 7 numbers (position + quaternion)."),
       "01_anatomy.ipynb", "armbook.anatomy.qpos_slice", aliases=("freejoint",)),
    _e("MJCF", "MJCF 模型文件", N_("MuJoCo's XML format that describes bodies, joints, geoms and sites."),
       "01_anatomy.ipynb", "armbook.models.load_model"),
    _e("Site", "site（标记点）", N_("A named point with a frame fixed to a body, used to mark the tool or a target."),
       "01_anatomy.ipynb", "armbook.models.site_id"),
    _e("nq and nv", "广义坐标与速度维数", N_("Lengths of MuJoCo's position and velocity vectors; a free joint makes them differ."),
       "01_anatomy.ipynb", "armbook.anatomy.qvel_slice", aliases=("nq",)),
    _e("Spherical wrist", "球面腕", N_("Three wrist axes that meet in one point, so position and orientation come apart."),
       "01_anatomy.ipynb", "armbook.anatomy.wrist_axes_centre"),
    _e("End effector", "末端执行器", N_("The part at the end of the arm that does the work, e.g. a gripper."),
       "01_anatomy.ipynb", "armbook.anatomy.end_effector_dof"),
    _e("Frame", "坐标系", N_("An origin and three axes that positions and orientations are expressed in."),
       "02_pose_and_frames.ipynb", "armbook.frames.joint_frames"),
    _e("Base frame", "基座坐标系", N_("The frame fixed to the robot's base, which need not be the world frame."),
       "02_pose_and_frames.ipynb", "armbook.base.MovableBase"),
    _e("Tool frame", "工具坐标系", N_("The frame attached to the tool at the TCP."),
       "02_pose_and_frames.ipynb", "armbook.frames.transform_point"),
    _e("Homogeneous transform", "齐次变换", N_("A 4x4 matrix [R p; 0 1] that rotates and translates in one product."),
       "02_pose_and_frames.ipynb", "armbook.frames.make_transform"),
    _e("Rotation matrix", "旋转矩阵", N_("A 3x3 orthonormal matrix with determinant +1 that describes an orientation."),
       "02_pose_and_frames.ipynb", "armbook.so3.check_rotation"),
    _e("Quaternion", "四元数", N_("Four numbers (w, x, y, z) of unit length that describe an orientation."),
       "02_pose_and_frames.ipynb", "armbook.so3.quat_to_mat"),
    _e("Axis-angle", "轴角", N_("An orientation as a rotation by an angle about a unit axis; axis times angle is the rotation vector."),
       "02_pose_and_frames.ipynb", "armbook.so3.mat_to_axis_angle", aliases=("rotation vector",)),
    _e("Joint space", "关节空间", N_("The space of joint vectors q, as opposed to the tool's space."),
       "02_pose_and_frames.ipynb", "armbook.joints.get_q"),
    _e("DH parameters", "DH 参数", N_("Four numbers (a, α, d, θ) per joint that define the chain of transforms."),
       "03_forward_kinematics.ipynb", "armbook.dh.dh_table_from_model", aliases=("Denavit",)),
    _e("Stale kinematics", "过期的运动学结果", N_("Positions or Jacobians read before recomputing them for the current qpos."),
       "03_forward_kinematics.ipynb", "armbook.jacobian.site_jacobian", aliases=("stale",)),
    _e("Annulus", "圆环", N_("The ring |L1 - L2| <= r <= L1 + L2 that a planar 2-link arm reaches."),
       "04_workspace.ipynb", "armbook.workspace.annulus_radii"),
    _e("Elbow up / elbow down", "肘部向上 / 向下", N_("The two mirror-image configurations that reach the same point."),
       "04_workspace.ipynb", "armbook.planar.ik_2link", aliases=("two elbows",)),
    _e("Quick distance test", "距离快速检查", N_("A target farther from the base than all links end to end is unreachable."),
       "04_workspace.ipynb", "armbook.workspace.quick_distance_test"),
    _e("Joint limit", "关节限位", N_("The allowed range of a joint, which cuts pieces out of the workspace."),
       "05_workspace_6axis.ipynb", "armbook.joints.check_q"),
    _e("Self-collision", "自碰撞", N_("The arm touching itself, its pedestal or the floor."),
       "05_workspace_6axis.ipynb", "armbook.studies.ch05_workspace_6axis.collision_flags"),
    _e("Finite difference", "有限差分", N_("A derivative estimated from function values a small step ε apart."),
       "06_jacobian.ipynb", "armbook.jacobian.numeric_jacobian"),
    _e("Manipulability", "可操作度", N_("Yoshikawa's w = √det(J Jᵀ): how freely the tool can move; 0 at a singularity."),
       "06_jacobian.ipynb", "armbook.jacobian.manipulability"),
    _e("Manipulability ellipse", "可操作度椭圆", N_("The tool velocities that unit joint speed can produce, with axes σ_i u_i."),
       "06_jacobian.ipynb", "armbook.jacobian.ellipse_outline"),
    _e("Singular value", "奇异值", N_("σ_i of J = U Σ Vᵀ: how much tool motion one unit of joint motion v_i gives."),
       "07_singularities.ipynb", "armbook.singularity.singular_values"),
    _e("Singular value decomposition (SVD)", "奇异值分解", N_("J = U Σ Vᵀ: tool directions, their gains and joint combinations."),
       "07_singularities.ipynb", "armbook.singularity.lost_direction"),
    _e("Pseudo-inverse", "伪逆", N_("J⁺, which inverts every direction by 1/σ and so explodes near a singularity."),
       "07_singularities.ipynb", "armbook.singularity.pinv_step"),
    _e("Damped least squares (DLS)", "阻尼最小二乘", N_("Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ Δx: a step that stays bounded near singularities."),
       "07_singularities.ipynb", "armbook.singularity.dls_step"),
    _e("Damping factor λ", "阻尼系数", N_("DLS's λ: the largest gain is 1/(2λ), bought with slower convergence."),
       "07_singularities.ipynb", "armbook.singularity.dls_gain_max", aliases=("the damping λ",)),
    _e("Boundary singularity", "边界奇异", N_("The arm fully stretched (or folded): it cannot move along its own line."),
       "07_singularities.ipynb", "armbook.studies.ch07_singularities.near_straight_q", aliases=("boundary singularities",)),
    _e("Wrist singularity", "腕部奇异", N_("J5 = 0: the J4 and J6 axes line up and only q4 + q6 matters."),
       "07_singularities.ipynb", "armbook.studies.ch07_singularities.arm6_singular_poses"),
    _e("Shoulder singularity", "肩部奇异", N_("The wrist centre on the J1 axis: turning J1 does not move it."),
       "07_singularities.ipynb", "armbook.studies.ch07_singularities.arm6_singular_poses",
       aliases=("shoulder singularities",)),
    _e("Jacobian iteration", "雅可比迭代法", N_("IK by repeated small steps: error, Jacobian, joint step, update, until converged."),
       "08_inverse_kinematics.ipynb", "armbook.ik.IKSolver.solve"),
    _e("Orientation error", "姿态误差", N_("The rotation still missing to the target, as axis times angle (rad)."),
       "08_inverse_kinematics.ipynb", "armbook.ik.orientation_error", aliases=("axis times an angle",)),
    _e("Wrist centre", "腕部中心", N_("The point where a spherical wrist's axes meet; the first three joints place it."),
       "08_inverse_kinematics.ipynb", "armbook.ik_analytic.SphericalWristIK.wrist_centre"),
    _e("Closed-form IK", "解析逆解", N_("All IK solutions from formulas, here by splitting the arm at the wrist centre."),
       "08_inverse_kinematics.ipynb", "armbook.ik_analytic.analytic_ik", aliases=("closed form",)),
    _e("Multiple solutions", "多解", N_("Up to 8 joint vectors for one pose of a 6-axis arm; one must be chosen."),
       "08_inverse_kinematics.ipynb", "armbook.ik_choice.select_solution", aliases=("several solutions",)),
    _e("Null space", "零空间", N_("The joint motions that leave the tool still; N = I - J⁺J projects onto them."),
       "09_redundancy.ipynb", "armbook.redundancy.nullspace_projector"),
    _e("Null-space bias", "零空间偏置", N_("A secondary goal added through N, so that it cannot move the tool."),
       "09_redundancy.ipynb", "armbook.redundancy.projected_bias_step"),
    _e("Self-motion", "自运动", N_("Moving the joints through the null space while the tool stays where it is."),
       "09_redundancy.ipynb", "armbook.redundancy.self_motion_step"),
    _e("Step size α", "步长", N_("The fraction of each linearised IK step taken; too large overshoots."),
       "10_troubleshooting.ipynb", "armbook.troubleshooting.naive_ik", aliases=("step size",)),
    _e("Warm start", "热启动", N_("Starting IK from the arm's current configuration, so it lands on the nearby solution."),
       "10_troubleshooting.ipynb", "armbook.ik.solve_ik"),
    _e("Pick and place", "抓取与放置", N_("Grasp an object, carry it and put it down at a target: the key poses, the path, the run."),
       "11_pick_and_place.ipynb", "armbook.motion_plan.PickPlacePlanner"),
    _e("Key pose", "关键位姿", N_("A tool pose the task must pass through (pre-grasp, grasp, lift, carry, pre-place, place, retreat)."),
       "11_pick_and_place.ipynb", "armbook.grasp.key_poses", aliases=("key poses",)),
    _e("Slerp", "球面线性插值", N_("Rotation turned about one fixed axis at a steady rate: R(s) = R_a exp(s log(R_aᵀ R_b))."),
       "11_pick_and_place.ipynb", "armbook.trajectory.slerp"),
    _e("Minimum-jerk profile", "最小加加速度轨迹", N_("Timing s(τ) = 10τ³ - 15τ⁴ + 6τ⁵: starts and stops at rest, with zero acceleration."),
       "11_pick_and_place.ipynb", "armbook.trajectory.minimum_jerk", aliases=("minimum-jerk", "minimum jerk")),
    _e("Position servo", "位置伺服", N_("An actuator that pushes its joint towards a commanded value, like a spring of stiffness kp."),
       "11_pick_and_place.ipynb", "armbook.physics.Simulation"),
)


# --- the term table for the Chinese edition -----------------------------------------------------

#: How the Chinese edition renders the glossary's terms, beyond each entry's ``chinese``: the
#: forms that count as the standard term (``accepted``), the renderings that contradict it
#: (``avoid``), and whether every message whose English uses the term must use it too
#: (``required``, for the core terms; the English is matched by ``english``, a regular expression,
#: outside inline code and math). :func:`term_table` joins this with the entries.
CHINESE_TERM_RULES: dict[str, dict] = {
    "Forward kinematics (FK)": dict(accepted=("正运动学", "FK"), avoid=("前向运动学", "顺运动学"),
                                    english=r"\bforward kinematics\b"),
    "Inverse kinematics (IK)": dict(accepted=("逆运动学", "IK"), avoid=("反向运动学", "逆向运动学", "反运动学"),
                                    english=r"\binverse kinematics\b"),
    "Jacobian": dict(accepted=("雅可比",), avoid=("雅克比", "雅各比", "亚可比"), english=r"\bJacobians?\b"),
    "Singularity": dict(accepted=("奇异",), avoid=("奇点",), english=r"\bsingularit(y|ies)\b"),
    "Damped least squares (DLS)": dict(accepted=("阻尼最小二乘", "DLS"), avoid=("阻尼最小平方",),
                                       english=r"\bdamped least squares\b"),
    "Pseudo-inverse": dict(accepted=("伪逆",), avoid=("假逆",), english=r"\bpseudo-?inverses?\b"),
    "Null space": dict(accepted=("零空间",), avoid=("空空间", "零化空间"), english=r"\bnull[- ]spaces?\b"),
    "Workspace": dict(accepted=("工作空间",), avoid=("工作区域", "工作范围"), english=r"\bworkspaces?\b"),
    "Degree of freedom (DOF)": dict(accepted=("自由度",), avoid=(), english=r"\bdegrees? of freedom\b"),
    "Pose": dict(accepted=("位姿",), avoid=("姿势",), english=r"\bposes?\b"),
    "Homogeneous transform": dict(accepted=("齐次变换",), avoid=("同质变换", "齐次转换"),
                                  english=r"\bhomogeneous transforms?\b"),
    "DH parameters": dict(accepted=("DH 参数",), avoid=("DH参数", "D-H 参数"), english=r"\bDH parameters?\b"),
    "End effector": dict(accepted=("末端执行器",), avoid=("末端效应器", "终端执行器", "末端作用器"),
                         english=r"\bend[- ]effectors?\b"),
    "Joint limit": dict(accepted=("关节限位",), avoid=("关节极限",), english=r"\bjoint limits?\b"),
    "Manipulability": dict(accepted=("可操作度",), avoid=("可操纵性", "可操纵度"), english=r"\bmanipulability\b"),
    "Quaternion": dict(accepted=("四元数",), avoid=("四元素",), english=r"\bquaternions?\b"),
    "Site": dict(accepted=("site",), avoid=("站点",)),
    "Tool centre point (TCP)": dict(accepted=("工具中心点", "TCP"), avoid=("刀具中心点",)),
    "Self-collision": dict(accepted=("自碰撞",), avoid=("自我碰撞",)),
    "Warm start": dict(accepted=("热启动",), avoid=("暖启动",)),
    "Spherical wrist": dict(accepted=("球面腕", "球形手腕"), avoid=("球状手腕",)),
}


@dataclass(frozen=True)
class Term:
    """A row of the term table: the English term, its standard Chinese term and the rules above."""

    english: str
    chinese: str
    accepted: tuple[str, ...]
    avoid: tuple[str, ...]
    required: bool
    pattern: re.Pattern | None


def term_table() -> list[Term]:
    """Every term of :data:`CONCEPTS` and :data:`GLOSSARY` with its Chinese rendering and rules."""
    table = []
    for e in CONCEPTS + GLOSSARY:
        rule = CHINESE_TERM_RULES.get(e.term, {})
        english = rule.get("english")
        table.append(Term(e.term, e.chinese, tuple(rule.get("accepted", (e.chinese,))), tuple(rule.get("avoid", ())),
                          english is not None, re.compile(english, re.IGNORECASE) if english else None))
    return table


# --- rendering ----------------------------------------------------------------------------------


def _cell(text: str) -> str:
    """Text made safe for a Markdown table cell (no pipes, no line breaks)."""
    return " ".join(str(text).split()).replace("|", "\\|")



def markdown_table(entries: Sequence[Entry], *, mujoco_column: bool | None = None) -> str:
    """The entries as a Markdown table: term and Chinese term, meaning, [MuJoCo,] chapter link, armbook object.

    The chapter column links to the notebook by its relative file name (``[8](08_....ipynb)``),
    which JupyterLab opens and the HTML export rewrites to the chapter's page. The MuJoCo column
    is shown when ``mujoco_column`` is True, or (default) when any entry has one.
    """
    entries = list(entries)
    if not entries:
        raise InputValueError("markdown_table needs at least one entry")
    if mujoco_column is None:
        mujoco_column = any(e.in_mujoco for e in entries)
    head = [tr("Term · 中文"), tr("Meaning"), *([tr("In MuJoCo")] if mujoco_column else []),
            tr("Chapter"), tr("In armbook")]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    chinese_first = language() == "zh"
    for e in entries:
        # The Chinese term goes under the English one (in the Chinese edition, the English under the
        # Chinese): in a column of its own, a browser's automatic table layout squeezes CJK text to
        # one character per line (it may break anywhere).
        first, second = (e.chinese, e.term) if chinese_first else (e.term, e.chinese)
        row = [f"**{_cell(first)}**<br>{_cell(second)}", _cell(translated(e.meaning))]
        if mujoco_column:
            row.append(_cell(translated(e.in_mujoco)) or "–")
        row += [f"[{e.chapter}]({e.notebook})", f"`{_cell(e.function)}`"]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


# --- checking -----------------------------------------------------------------------------------


def resolve(dotted: str):
    """The object a dotted path names: the longest importable module prefix, then attributes.

    ``"armbook.fk.KinematicChain.fk"`` imports ``armbook.fk`` and returns
    ``KinematicChain.fk``. Raises ImportError (module) or AttributeError (attribute) with a
    message naming the part that is missing; only paths inside ``armbook`` are accepted.
    """
    if not isinstance(dotted, str) or not re.fullmatch(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)*", dotted):
        raise InputValueError(f"not a dotted Python path: {dotted!r}")
    parts = dotted.split(".")
    if parts[0] != "armbook":
        raise InputValueError(f"{dotted!r} is not inside the armbook package")
    module, k = None, len(parts)
    while k > 0:
        try:
            module = importlib.import_module(".".join(parts[:k]))
            break
        except ModuleNotFoundError as err:
            if err.name != ".".join(parts[:k]) and not ".".join(parts[:k]).startswith(str(err.name) + "."):
                raise  # the module exists but one of *its* imports is missing
            k -= 1
    obj = module
    for i in range(k, len(parts)):
        if not hasattr(obj, parts[i]):
            where = ".".join(parts[:i])
            if i == k:  # missing right below the last module: no such module or module-level name
                raise ImportError(f"cannot import {dotted}: {where} has no submodule or attribute {parts[i]!r}")
            raise AttributeError(f"{where} has no attribute {parts[i]!r} (looking up {dotted})")
        obj = getattr(obj, parts[i])
    return obj


def _notebook_text(path: Path) -> str:
    """Every cell's source, joined; the .ipynb read as plain JSON (nbformat's import costs a kernel a second)."""
    nb = json.loads(Path(path).read_text(encoding="utf-8"))
    return "\n".join("".join(c["source"]) if isinstance(c["source"], list) else c["source"] for c in nb["cells"])


@dataclass(frozen=True)
class CheckReport:
    """What :func:`check_entries` found: ``count`` entries checked, and one line per problem."""

    count: int
    problems: tuple[str, ...]

    @property
    def ok(self) -> bool:
        return not self.problems

    def __bool__(self) -> bool:
        return self.ok

    def __str__(self) -> str:
        if self.ok:
            return tr("all {count} links and functions verified", count=self.count)
        return (tr("{n} problem(s) in {count} entries:", n=len(self.problems), count=self.count) + "\n"
                + "\n".join(f"  - {p}" for p in self.problems))


def check_entries(entries: Iterable[Entry], notebooks_dir: Path | str = NOTEBOOKS_DIR, *,
                  mentions: bool = True) -> CheckReport:
    """Verify every entry, collecting all problems instead of stopping at the first.

    For each entry: the term, Chinese term and meaning are non-empty (the meaning one line);
    the notebook name has the form NN_name.ipynb and the file exists in ``notebooks_dir``;
    with ``mentions``, the notebook's text contains the term or one of its spellings
    (case-insensitive, line breaks read as spaces); and the armbook object imports (:func:`resolve`). Terms must be unique.
    """
    entries = list(entries)
    folder = Path(notebooks_dir)
    problems: list[str] = []
    texts: dict[str, str] = {}
    seen: set[str] = set()
    for e in entries:
        label = repr(e.term) if e.term else tr("an entry without a term")
        for field in ("term", "chinese", "meaning", "notebook", "function"):
            if not str(getattr(e, field)).strip():
                problems.append(tr("{label}: empty {field}", label=label, field=field))
        if "\n" in e.meaning:
            problems.append(tr("{label}: the meaning must be one line", label=label))
        if e.term.lower() in seen:
            problems.append(tr("{label}: listed twice", label=label))
        seen.add(e.term.lower())
        if not _NOTEBOOK_NAME.match(e.notebook):
            problems.append(tr("{label}: notebook {notebook!r} is not of the form NN_name.ipynb", label=label,
                                notebook=e.notebook))
        elif not (folder / e.notebook).is_file():
            problems.append(tr("{label}: notebook {notebook} does not exist in {folder}", label=label, notebook=e.notebook,
                                folder=folder))
        elif mentions:
            if e.notebook not in texts:
                texts[e.notebook] = " ".join(_notebook_text(folder / e.notebook).lower().split())
            if not any(" ".join(s.lower().split()) in texts[e.notebook] for s in e.spellings()):
                problems.append(tr("{label}: {notebook} never mentions it (looked for {spellings})", label=label,
                                    notebook=e.notebook, spellings=e.spellings()))
        if e.function.strip():
            try:
                resolve(e.function)
            except (ImportError, AttributeError, ValueError) as err:
                problems.append(tr("{label}: {function} does not import ({error}: {message})", label=label,
                                    function=e.function, error=type(err).__name__, message=err))
    return CheckReport(len(entries), tuple(problems))
