# ---
# jupyter:
#   jupytext:
#     cell_metadata_filter: -all
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.7
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# [English](../01_anatomy.ipynb) · **中文**

# %% [markdown]
# # 1 · 机械臂的构成：连杆、关节与自由度
#
# **学习目标。** 学完本章，你能够
#
# 1. 把 MJCF 模型读成由 body、joint、geom 和 site（标记点）组成的树（`pos`、`axis`、`range`、`size`），并从模型文件中列出本书 6 轴机械臂的连杆和关节；
# 2. 说出哪些关节会带动给定的 body；
# 3. 证明机械臂的三根腕部轴线交于一点，并说明为什么这能把“工具在哪里”与“工具朝向哪里”分开；
# 4. 按名称查找部件，而不掉进 MuJoCo 静默返回 `-1` 的陷阱；
# 5. 计算自由度，并分清 MuJoCo 的 `nq` 与 `nv`。
#
# 机械臂由刚性的**连杆**（links）通过**关节**（joints）连接而成。本章把一台机械臂拆开来看：先看一个玩具模型，再看贯穿全书的 6 轴机械臂 `models/arm6.xml`。它是按原始章节的连杆参数搭建的教学模型（并非厂商的 CAD 模型；其余数值都是合理的取值，并在 XML 文件中有说明）。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import numpy as np

import armbook  # noqa: F401  (first: it picks MuJoCo's OpenGL backend before mujoco is imported)
import mujoco
# Built on armbook.anatomy (this chapter's concept module)
from armbook.anatomy import (axis_angle_deg, end_effector_dof, format_body_table, format_body_tree,
                             format_dof_table, format_joint_table, qpos_slice, qvel_slice, wrist_axes_centre)
from armbook.joints import path_joints, sample_q, scalar_joints, set_q
from armbook.models import check_id, joint_id, load, load_model, site_id
from armbook.exercises.ch01_anatomy import EXERCISE_1_2_XML, check_exercise_1_1, check_exercise_1_2

ARM_JOINTS = [j.name for j in path_joints(load_model("arm6"), "end_effector")]  # j1..j6: the chain to the tool

# %% [markdown]
# ## 由连杆和关节组成的串联链
#
# 工业机械臂是一条**串联链**（serial chain）：从基座到工具，每个关节把一根连杆连到下一根连杆。
#
# ```
# base ─J1─ link1 ─J2─ link2 ─J3─ link3 ─J4─ link4 ─J5─ link5 ─J6─ link6 (flange) ── tool
# ```
#
# 连杆是刚性的；关节为下一根连杆增加一种运动方式，用一个数来描述，即**关节变量**。几乎所有机械臂都只用两类关节：
#
# | MuJoCo 名称 | 教科书名称 | 运动 | 关节变量 | 单位 |
# |---|---|---|---|---|
# | `hinge` | 旋转关节（revolute joint） | 绕固定轴转动 | 角度 $\theta$ | rad |
# | `slide` | 移动关节（prismatic joint） | 沿固定轴平移 | 距离 $d$ | m |
#
# 我们的机械臂有六个旋转关节；唯一的移动关节是夹爪的两根手指。
#
# ## 用玩具模型认识 MJCF 元素
#
# MuJoCo 用一种 XML 格式 MJCF 来描述机器人。搭建一台机械臂需要四种元素：
#
# * `<body>` 是一根刚性连杆。body 可以嵌套，子 body 的 `pos` 是其坐标系相对父坐标系的偏移：这个偏移*就是*连杆长度。
# * body 内部的 `<joint>` 说明该 body 相对其父 body 如何运动：一个 `name`、一个 `type`（`hinge` 或 `slide`）、一根在 body 自身坐标系中给出的 `axis`，以及一个 `range`。
# * `<geom>` 给 body 一个形状（用于碰撞检测和绘制），由其 `type` 和 `size` 确定。
# * `<site>` 是没有质量、不参与碰撞的标记点，例如工具中心点。
#
# 下面是一个完整的模型，有两个 body、每种关节各一个、每种常见几何类型各一个 geom：

# %%
TOY_XML = """
<mujoco model="toy">
  <compiler angle="radian"/>
  <worldbody>
    <geom name="pedestal" type="cylinder" pos="0 0 0.03" size="0.05 0.03"/>
    <body name="arm" pos="0 0 0.06">
      <joint name="shoulder" type="hinge" axis="0 1 0" range="-1.57 1.57"/>
      <geom name="arm_geom" type="capsule" fromto="0 0 0  0 0 0.3" size="0.025"/>
      <body name="slider" pos="0 0 0.3">
        <joint name="extend" type="slide" axis="0 0 1" range="0 0.1"/>
        <geom name="slider_geom" type="box" pos="0 0 0.05" size="0.015 0.015 0.05"/>
        <geom name="knob" type="sphere" pos="0 0 0.1" size="0.02"/>
        <site name="tip" pos="0 0 0.12" size="0.01"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
toy = mujoco.MjModel.from_xml_string(TOY_XML)
print(format_body_tree(toy))

# %% [markdown]
# 打印结果是从编译后的模型中读回的，因此它反映的是 MuJoCo 对每一行的理解。底座属于 `world`，即每个模型都有的固定根节点。`arm` 挂在世界原点上方 0.06 m 处，绕自身的 $Y$ 轴转动；`slider` 位于 arm 上方 0.3 m 处，沿自身的 $Z$ 轴滑动。三个 `size` 数值的含义取决于 geom 类型：
#
# | geom 类型 | 形状 | `size` 的含义 |
# |---|---|---|
# | `sphere` | 球 | 半径 |
# | `capsule` | 两端带半球帽的圆柱（最常用的连杆形状） | 半径、圆柱部分的半长（或用 `fromto` 给出两个端点） |
# | `cylinder` | 平底圆柱 | 半径、半高 |
# | `box` | 长方体 | 沿 $x$、$y$、$z$ 的三个半尺寸 |
#
# 尺寸都是*半*尺寸：上面的底座 `size="0.05 0.03"`，高 0.06 m。
#
# 第一行里藏着一个陷阱：除非模型写明 `<compiler angle="radian"/>`（本书的模型都写了），MJCF 的角度单位是**度**。没有这一行，`range="-1.57 1.57"` 就是 ±1.57 度：

# %%
toy_in_degrees = mujoco.MjModel.from_xml_string(TOY_XML.replace('<compiler angle="radian"/>', ""))
for name, m in [("with angle=radian", toy), ("without it", toy_in_degrees)]:
    lo, hi = m.jnt_range[joint_id(m, "shoulder")]
    print(f"{name:>18}: shoulder range {lo:+.4f} .. {hi:+.4f} rad = {np.degrees(lo):+.2f} .. {np.degrees(hi):+.2f} deg")

# %% [markdown]
# 给两个关节变量赋值（弧度、米），运行运动学计算，末端就落在几何关系所给出的位置：它距肩部 $0.3 + d + 0.12$ m，因此 $p_\text{tip} = (0, 0, 0.06) + (0.42 + d)\,(\sin\theta, 0, \cos\theta)$。

# %%
toy_data = mujoco.MjData(toy)
theta, d = 0.5, 0.08  # rad, m
toy_data.qpos[:] = [theta, d]
mujoco.mj_kinematics(toy, toy_data)
p_hand = np.array([0, 0, 0.06]) + (0.42 + d) * np.array([np.sin(theta), 0, np.cos(theta)])
print(f"MuJoCo tip {toy_data.site_xpos[site_id(toy, 'tip')].round(6)} m, by hand {p_hand.round(6)} m")

# %% [markdown]
# ## 走一遍真实的机械臂
#
# 6 轴机械臂是同样的思路，只是 body 更多。它的树（取自模型）：

# %%
arm, arm_data = load("arm6")
print(format_body_tree(arm, details=False))

# %% [markdown]
# 要抓取的 `block` 直接挂在 `world` 下。每个 body 相对其父 body 的偏移，以及每个关节及其在 body 坐标系中的轴：

# %%
print(format_body_table(arm))
print()
print(format_joint_table(arm))

# %% [markdown]
# 有三点值得注意：
#
# * “连杆长度”就是 `pos` 偏移：上臂是 `link3.pos`，在肩部轴线上方 0.26 m；前臂是 `link4.pos` $= (-0.28, 0, 0.03)$，所以本章说的“0.28 m”只是它沿前臂方向的分量（最后一列给出完整的 0.2816 m）。
# * `link5` 和 `link6` 的偏移为零：J4、J5 和 J6 共用一个原点，即腕部中心。
# * 手指关节是朝相反方向张开的移动关节，沿 `link6` 的 $\pm Y$ 方向（工具指向 `link6` 的 $-X$ 方向）。
#
# ## 名称与 id：MuJoCo 静默返回的 `-1`
#
# MuJoCo 的数组按 **id** 索引；`mujoco.mj_name2id(model, kind, name)` 把名称转换成 id，但有两个陷阱。对于它不认识的名称，它返回 **-1**，而 NumPy 会把下标 -1 静默地理解为“最后一个”。另外，`kind`（`mjOBJ_BODY`、`mjOBJ_JOINT`、`mjOBJ_SITE` 等）必须与名称对应：每一类对象都有自己的名称和 id，所以 `finger_left` 既是一个 body，*也*是一个 joint，两者 id 不同。这两种错误得到的都是数字，而不是报错：

# %%
tcp_as_body = mujoco.mj_name2id(arm, mujoco.mjtObj.mjOBJ_BODY, "end_effector")  # a site, asked for as a body
print(f"mj_name2id(mjOBJ_BODY, 'end_effector') = {tcp_as_body}: xpos[{tcp_as_body}] = {arm_data.xpos[tcp_as_body]} m, "
      f"which is the last body, {arm.body(arm.nbody - 1).name!r}")
j_finger = mujoco.mj_name2id(arm, mujoco.mjtObj.mjOBJ_JOINT, "finger_left")
b_finger = mujoco.mj_name2id(arm, mujoco.mjtObj.mjOBJ_BODY, "finger_left")
print(f"'finger_left' is joint {j_finger} and body {b_finger}; xpos[{j_finger}] is the position of body "
      f"{arm.body(j_finger).name!r}, not of the finger")
for lookup in (lambda: site_id(arm, "end_efector"), lambda: check_id(arm, "body", tcp_as_body)):
    try:
        lookup()
    except (KeyError, ValueError) as err:
        print(f"armbook refuses: {type(err).__name__}: {err}")

# %% [markdown]
# armbook 的 `site_id`、`joint_id` 和 `body_id`（在 `armbook.models` 中）固定了对象类别，并且在 `mj_name2id` 会返回 -1 的地方直接报错，同时列出实际存在的名称；`check_id` 会拒绝 $0 \ldots n-1$ 以外的 id。
#
# ## 练习 1.1：哪些关节会带动一个 body？
#
# 一个关节会带动它自己所在的 body，以及树中位于其下的一切。根据上面的表格回答：哪些关节会带动 body `finger_right`？关节 `finger_right` 是什么类型，它在所属 body 坐标系中的轴是什么？下面给出的是一个典型的初次尝试：先读检查器的反馈，然后修改答案并重新运行该单元格。
#
# <details><summary>提示</summary>
#
# 从 `finger_right` 沿树向上走到 `world`，收集沿途每个 body 的关节。轴就是关节表中的 `axis` 列，它是在 body 自身坐标系中给出的。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# `finger_right` 挂在 `link6` 下，`link6` 挂在 `link5` 下……再往上是 `link1`、`base`、`world`：带动它的是 `j1` 到 `j6` 以及它自己的关节。`finger_left` 是兄弟节点而不是祖先，所以它不会带动 `finger_right`。该关节是移动关节（范围以米为单位），轴为 $(0, -1, 0)$：它朝 $-Y$ 方向张开，与 `finger_left` 相反。
#
# ```python
# my_joints = ["j1", "j2", "j3", "j4", "j5", "j6", "finger_right"]
# my_type, my_axis = "slide", (0, -1, 0)
# ```
#
# </details>

# %%
my_joints = ["finger_left", "finger_right"]  # the gripper's two joints
my_type, my_axis = "slide", (0, 1, 0)
print(check_exercise_1_1(my_joints, my_type, my_axis))

# %% [markdown]
# ## 实时演示：操纵机械臂
#
# 每个机械臂关节一个滑块（单位为度），另有一个 `gripper` 滑块同时控制两根手指。读数显示 **TCP**（工具中心点，即 site `end_effector`）在世界坐标系中的位姿：它的位置，以及用四元数 $(w, x, y, z)$ 和旋转矩阵表示的姿态。细线是腕部轴线：让 J5 经过零点，观察 J4 和 J6 两条线如何重合。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.anatomy import arm_explorer

explorer = arm_explorer()
explorer.offline("j1", np.linspace(-150, 150, 25), title="Sweep J1 (base rotation) from -150 to 150 deg")
explorer.offline("j5", np.linspace(-60, 60, 25), title="Sweep J5 (wrist pitch) through 0: J4 and J6 line up")
explorer.offline("gripper", np.linspace(0.0, 0.03, 21), title="Open the gripper from 0 to 0.03 m per finger")
explorer

# %% [markdown]
# ## 球面腕（spherical wrist）
#
# 最后三根轴 J4（前臂横滚）、J5（腕部俯仰）和 J6（工具横滚）被设计成穿过同一点，即**腕部中心**（wrist centre），就像人的手腕一样。我们把它当作关于直线的命题来检验：MuJoCo 用一个锚点（`data.xanchor`）和一个方向（`data.xaxis`）给出每根旋转关节轴在世界坐标系中的位置，`wrist_axes_centre` 求出离这三条直线最近的点（最小二乘意义下），以及每条直线离该点有多远。五个随机构型：

# %%
arm_joints = scalar_joints(arm, ARM_JOINTS)
j3 = joint_id(arm, "j3")
rng = np.random.default_rng(1)
for q in sample_q(arm_joints, 5, rng):
    set_q(arm, arm_data, arm_joints, q)
    mujoco.mj_kinematics(arm, arm_data)
    centre, distances = wrist_axes_centre(arm, arm_data)
    print("q =", " ".join(f"{v:6.1f}" for v in np.degrees(q)), "deg")
    print(f"   closest point {centre.round(4)} m, worst axis distance {distances.max():.1e} m, "
          f"distance to the J3 anchor {np.linalg.norm(centre - arm_data.xanchor[j3]):.4f} m")

# %% [markdown]
# 三根轴与公共点的偏差约为 $10^{-16}$ m，即双精度的舍入误差：它们确实相交，而且该点与 J3 锚点始终相距 0.2816 m（它就是 `link4` 的原点）。
#
# **为什么这很重要。** J4 到 J6 让手腕*绕*腕部中心转动，因此腕部中心的位置只取决于 J1 到 J3，而 J4 到 J6 仍能把工具转到（几乎）任意姿态。于是逆运动学可以一分为二（第 8 章）：先用 J1 到 J3 确定腕部中心的位置，再用 J4 到 J6 确定工具的姿态。当 J5 = 0 时，J4 与 J6 的轴重合，机械臂失去一个运动方向：这就是第 7 章的腕部奇异。小结之后的深入探讨会对这两个结论做定量检验。
#
# ## 自由度（degrees of freedom）
#
# 机械臂的**自由度**（degrees of freedom，DOF）是它能够独立运动的方式的数目；对串联机械臂而言，就是带动工具的关节数。原始章节的表格：
#
# | 机器人 | 自由度 | 能做什么 |
# |---|---|---|
# | 2 轴平面机械臂 | 2 | 把末端放到所在平面内的某一点，但无法控制末端的方向 |
# | 3 轴平面机械臂（SCARA 的手臂部分） | 3 | 平面内的一点，外加绕平面法线的一个转动 |
# | 6 轴工业机械臂 | 6 | 在其工作空间内，工具的任意位置和任意姿态 |
# | 7 轴协作机械臂 | 7 | 同样的六个，再加一个冗余自由度：工具保持不动时肘部仍可运动 |
#
# （“所在平面内的某一点”指的是[第 4 章](04_workspace.ipynb)中圆环形工作空间里的一点；真实的 SCARA 有 4 个关节，分别对应 $x$、$y$、$z$ 和一个转动。）
#
# **为什么是六个？** 确定一个刚体的位置需要六个数：三个表示位置，三个表示姿态（例如横滚、俯仰、偏航）。关节更少就无法同时设定这六个数；关节更多则有富余。“任意”是有附加条件的，[第 4 章](04_workspace.ipynb)会以二连杆机械臂为例推导清楚：目标必须在工作空间内、在关节限位之内，并且远离像腕部伸直这样的奇异位形。
#
# **末端执行器**（end effector）是实际干活的部件（夹爪、吸盘、焊枪）；**TCP** 则是任务所关心的那个点。下面测量的是：在一个随机构型下，每个模型的 TCP 能在多少个独立方向上运动（即其雅可比矩阵的秩）：

# %%
for name, site, joint_names in [("planar_2link", "tip", None), ("planar_3link", "tip", None),
                                ("arm6", "end_effector", ARM_JOINTS)]:
    model, data = load(name)
    joints = scalar_joints(model, joint_names)
    set_q(model, data, joints, sample_q(joints, 1, rng)[0])
    print(f"{name:<13} {len(joints)} joints: its TCP can move in "
          f"{end_effector_dof(model, data, site, joint_names)} independent directions (of 6)")

# %% [markdown]
# ## 状态的计数：nq 与 nv
#
# MuJoCo 把模型的完整构型保存在 `data.qpos`（长度为 `model.nq`）中，把速度保存在 `data.qvel`（长度为 `model.nv`）中。旋转关节或移动关节各占一个；而物块是一个自由 body（`freejoint`），情况就不同了：

# %%
print(format_dof_table(arm))

# %% [markdown]
# 自由 body 有六个自由度，所以它的速度需要六个数：线速度（m/s）和角速度（rad/s）。它的位置却需要七个数：中心位置（3 个）和用**单位四元数** $(w, x, y, z)$ 表示的姿态（4 个），约束 $w^2 + x^2 + y^2 + z^2 = 1$ 又把多出的那个数抵消掉了。（之所以用四元数，是因为任何一组三个角度总会在某处失效，这和腕部伸直时的万向节问题是同一回事。）`ball` 关节就是其中转动的那一半：在 `qpos` 中占 4 个数，在 `qvel` 中占 3 个。因此对这台机械臂，nq = 6 + 2 + 7 = 15，nv = 6 + 2 + 6 = 14。物块在 `qpos` 中的部分：

# %%
block = arm_data.qpos[qpos_slice(arm, "block_free")]
p_block, quat_block = block[:3], block[3:]
print(f"block position {p_block} m, quaternion (w, x, y, z) {quat_block}, norm {np.linalg.norm(quat_block):.15f}")

# %% [markdown]
# 一个用于练习的模型，带有球关节肩部、三指夹爪和一个自由的包裹：

# %%
print(EXERCISE_1_2_XML)

# %% [markdown]
# ## 练习 1.2：计算一个模型的状态维数
#
# 不要编译上面的模型，数出它的 `nq`、`nv`，以及带动工具 site `tcp` 的自由度。单元格里保存的答案是一个典型的初次尝试：先读检查器的反馈，然后修改答案并重新运行该单元格。
#
# <details><summary>提示</summary>
#
# 列一张关节表，写出每个关节在 `qpos` 和 `qvel` 中的宽度（旋转关节和移动关节为 1 和 1，球关节为 4 和 3，自由关节为 7 和 6），然后对各列求和。对于工具，只保留从 `world` 到包含 `tcp` 的 body 这条路径上各 body 的关节，并按速度维数计数。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# | 关节 | 类型 | qpos | qvel | 是否带动 `tcp` |
# |---|---|---|---|---|
# | waist, elbow, wrist | hinge | 3 × 1 | 3 × 1 | 是，3 |
# | shoulder | ball | 4 | 3 | 是，3 |
# | finger_a, finger_b, finger_c | slide | 3 × 1 | 3 × 1 | 否（它们带动的是手指） |
# | parcel_free | free | 7 | 6 | 否（另一个分支） |
#
# 所以 nq = 3 + 4 + 3 + 7 = 17，nv = 3 + 3 + 3 + 6 = 15，工具有 3 + 3 = 6 个自由度。可以用 `m = mujoco.MjModel.from_xml_string(EXERCISE_1_2_XML); m.nq, m.nv` 验证。
#
# ```python
# my_nq, my_nv, my_tool_dof = 17, 15, 6
# ```
#
# </details>

# %%
my_nq, my_nv, my_tool_dof = 15, 15, 9  # "one number per degree of freedom", fingers included
print(check_exercise_1_2(my_nq, my_nv, my_tool_dof))

# %% [markdown]
# ## 自测
#
# 1. 在 MJCF 文件中，从哪里读出一根连杆的长度？这台机械臂从肘部到腕部的连杆有多长？
# 2. `<geom type="cylinder" size="0.05 0.03"/>` 有多高？
# 3. 为什么 J4、J5 或 J6 转动时腕部中心不动？这给 IK 求解器带来了什么好处？
# 4. J5 = 0 时会出什么问题？
# 5. 一个模型有 7 个旋转关节和两个自由 body。它的 `nq` 和 `nv` 是多少？
# 6. 你用 `mj_name2id(model, mjOBJ_BODY, name)` 查找一个 site。会出什么问题？
#
# <details><summary>答案</summary>
#
# 1. 在子 body 的 `pos` 中，即其坐标系在父坐标系中的偏移。对 `link4` 而言是 $(-0.28, 0, 0.03)$ m，所以肘部到腕部的距离是 0.2816 m。
# 2. 0.06 m：圆柱的第二个尺寸数值是它的半高。
# 3. 三根轴都穿过它，而绕某根轴的转动不会移动这根轴上的点。所以腕部中心只取决于 J1 到 J3：IK 求解器可以先确定它的位置（三个方程、三个未知数），再用 J4 到 J6 确定工具的姿态。
# 4. J4 与 J6 的轴重合，因此 J4 和 J6 产生相同的运动，TCP 只能在 5 个独立方向上运动；J4 + J6 是确定的，但两者之间如何分配却无法确定。
# 5. nq = 7 + 2 × 7 = 21，nv = 7 + 2 × 6 = 19。
# 6. 对象类别错了：如果存在同名的 body，它会找到这个 body（一个不同的对象）；否则返回 -1，而用 -1 作下标会静默地读到最后一个 body。应该用 `site_id(model, name)`。
#
# </details>
#
# ## 小结
#
# * 机械臂是由连杆和关节组成的串联链：旋转关节的变量是角度（rad），移动关节的变量是距离（m）。
# * 在 MJCF 中，`body` 的 `pos` 是它相对父 body 的偏移（即连杆长度）；`joint` 有类型、在 body 坐标系中的轴和范围；`geom` 给出形状（尺寸是半径和半尺寸）；`site` 标记一个点，例如 TCP。除非 compiler 指定弧度，角度都以度为单位。
# * 关节会带动它所在的 body 以及位于其下的一切。请用 armbook 的 `site_id`、`joint_id`、`body_id` 按名称查找：`mj_name2id` 对不存在的名称返回 -1（会被当作最后一个元素），而且需要匹配的 `mjtObj` 类别。
# * 机械臂的 J4、J5 和 J6 三根轴交于一点（误差约 $10^{-16}$ m）：腕部中心只取决于 J1 到 J3，这使 IK 可以拆分为位置和姿态两部分。
# * 六个自由度可以确定一个刚体的位置和姿态。MuJoCo 的 `nq` 统计位置量的个数，`nv` 统计速度的个数：arm6 分别是 15 和 14，因为自由物块的姿态是单位四元数（4 个数），而它的角速度只有 3 个分量。

# %% [markdown]
# ## 深入探讨：球面腕的定量检验
#
# *写给想看“腕部轴线交于一点”和“位置与姿态可以分开”背后数字的读者；本书其余部分不依赖本节。*
#
# 在比上面五个多得多的构型上取最坏情况：

# %%
worst, to_j3 = 0.0, []
for q in sample_q(arm_joints, 2000, rng):
    set_q(arm, arm_data, arm_joints, q)
    mujoco.mj_kinematics(arm, arm_data)
    centre, distances = wrist_axes_centre(arm, arm_data)
    worst = max(worst, distances.max())
    to_j3.append(np.linalg.norm(centre - arm_data.xanchor[j3]))
print(f"2000 configurations: worst distance of a wrist axis from the common point {worst:.1e} m")
print(f"distance from that point to the J3 anchor: {min(to_j3):.6f} .. {max(to_j3):.6f} m "
      f"(sqrt(0.28^2 + 0.03^2) = {np.hypot(0.28, 0.03):.6f} m)")

# %% [markdown]
# 现在检验拆分的两半：保持 J1 到 J3 不变、随机设定腕部关节，然后反过来。

# %%
tcp = site_id(arm, "end_effector")
q_fixed = sample_q(arm_joints, 1, rng)[0]
for label, free in [("J4-J6 random, J1-J3 fixed", slice(3, 6)), ("J1-J3 random, J4-J6 fixed", slice(0, 3))]:
    centres, tool_dirs, radii = [], [], []
    for q_random in sample_q(arm_joints, 300, rng):
        q = q_fixed.copy()
        q[free] = q_random[free]
        set_q(arm, arm_data, arm_joints, q)
        mujoco.mj_kinematics(arm, arm_data)
        centres.append(wrist_axes_centre(arm, arm_data)[0])
        radii.append(np.linalg.norm(arm_data.site_xpos[tcp] - centres[-1]))
        tool_dirs.append(-arm_data.site_xmat[tcp].reshape(3, 3)[:, 0])  # the tool points along -x of the TCP
    spread = np.ptp(np.array(centres), axis=0).max()
    widest = max(axis_angle_deg(tool_dirs[0], u) for u in tool_dirs)
    print(f"{label}:\n   wrist centre moves {spread:.1e} m, tool turns up to {widest:.0f} deg from its first direction, "
          f"TCP-to-centre distance {min(radii):.4f} .. {max(radii):.4f} m")

# %% [markdown]
# J1 到 J3 固定时，腕部中心保持不动（在舍入误差范围内），而工具在很大的方向范围内摆动，TCP 与中心始终相距 0.115 m，落在一个球面上。腕部关节固定、J1 到 J3 随机时，中心则在整个工作空间内移动。下面把从 TCP 位姿倒推腕部中心的结果，与三根轴的最小二乘交点作比较：

# %%
p_link6_tcp = arm.site_pos[tcp]
errors = []
for q in sample_q(arm_joints, 300, rng):
    set_q(arm, arm_data, arm_joints, q)
    mujoco.mj_kinematics(arm, arm_data)
    R_world_tcp = arm_data.site_xmat[tcp].reshape(3, 3)
    p_centre = arm_data.site_xpos[tcp] - R_world_tcp @ p_link6_tcp
    errors.append(np.linalg.norm(p_centre - wrist_axes_centre(arm, arm_data)[0]))
print(f"TCP offset in link6: {p_link6_tcp} m; wrist centre from the TCP pose, worst error {max(errors):.1e} m")

# %% [markdown]
# **腕部奇异预览。** J4 和 J6 都绕各自 body 的 $X$ 轴横滚，J5 位于两者之间。J5 = 0 时，没有任何东西让 J6 轴偏离 J4 轴：把 J4 转过某个角度、再把 J6 反转同样的角度，工具会回到原处。雅可比矩阵（第 6 章）的秩统计 TCP 能够运动的独立方向数：

# %%
j4, j6 = joint_id(arm, "j4"), joint_id(arm, "j6")
q = sample_q(arm_joints, 1, rng)[0]
for j5_deg in (0.0, 30.0):
    q[4] = np.radians(j5_deg)
    set_q(arm, arm_data, arm_joints, q)
    mujoco.mj_kinematics(arm, arm_data)
    angle = axis_angle_deg(arm_data.xaxis[j4], arm_data.xaxis[j6])
    dof = end_effector_dof(arm, arm_data, "end_effector", ARM_JOINTS)
    print(f"J5 = {j5_deg:4.1f} deg: angle between the J4 and J6 axes {angle:.1f} deg, "
          f"independent TCP motions {dof} of 6")

# %% [markdown]
# J4 轴与 J6 轴的夹角恰好等于 J5 的角度；手腕伸直时，TCP 少了一个运动方向。第 7 章会再回到这对 IK 求解器意味着什么。

# %% [markdown]
# ## 深入探讨：运动中的四元数关节
#
# *写给想知道 MuJoCo 如何把 14 个速度变成 15 个位置量的变化的读者；本书其余部分不依赖本节。*
#
# 让物块以 1 rad/s 绕世界 $Z$ 轴旋转一秒。MuJoCo 的 `mj_integratePos` 把 14 个速度变成 15 个位置量的变化；物块的六个速度变成一个新的四元数，转过 1 rad 时为 $(\cos\tfrac12, 0, 0, \sin\tfrac12)$，其范数仍为 1：

# %%
qvel = np.zeros(arm.nv)
qvel[qvel_slice(arm, "block_free")] = [0, 0, 0, 0, 0, 1.0]  # linear (m/s), then angular (rad/s)
qpos = arm_data.qpos.copy()
mujoco.mj_integratePos(arm, qpos, qvel, 1.0)
quat = qpos[qpos_slice(arm, "block_free")][3:]
print(f"after 1 s: quaternion {quat.round(6)}, expected {np.round([np.cos(0.5), 0, 0, np.sin(0.5)], 6)}, "
      f"norm {np.linalg.norm(quat):.15f}")
print(f"nq = {arm.nq} position numbers, nv = {arm.nv} velocities")

# %% [markdown]
# ## 深入探讨：常见的机械臂构型
#
# *介绍本书的机械臂在各种标准设计中处于什么位置，仅供了解；本书其余部分不依赖本节。*
#
# 我们的机械臂是几种标准设计之一。每种设计在可达范围、速度、刚度和简洁性之间有不同的取舍：
#
# | 构型 | 关节 | 优点 | 缺点 | 典型应用 |
# |---|---|---|---|---|
# | 关节型（articulated） | 6 个旋转关节，球面腕 | 能绕过障碍物，能设定任意工具姿态，占地小 | 工作空间难以直观想象，内部存在奇异位形 | 焊接、喷涂、机床上下料；**我们的 arm6** |
# | SCARA | 2 个平行的旋转关节 + 竖直移动关节 + 工具横滚 | 速度快，竖直方向刚度高，侧向略有柔顺 | 无法倾斜工具 | 装配、台面上的抓取与放置 |
# | Delta（并联，parallel） | 3 条手臂从固定基座连到一个轻质平台 | 非常快且精确，电机不随手臂运动 | 负载轻，工作空间小且呈穹顶形 | 食品分拣、包装 |
# | 龙门 / 直角坐标（gantry / Cartesian） | 3 个相互垂直的移动关节 | 简单、精确，运动学就是 $x, y, z$ | 需要围绕工作空间的大型框架 | 3D 打印机、数控机床、仓储拣选 |
# | 协作臂（collaborative） | 6 或 7 个带关节力矩传感的旋转关节 | 可以安全地与人协同工作，易于手把手示教 | 速度较慢，负载较轻 | 实验室自动化、人机协同装配 |
#
# （原始章节说协作臂“通常为 7 轴”。有些确实如此：Franka 机械臂有 7 个关节。但它同样提到的 Universal Robots 机械臂只有 6 个。）
