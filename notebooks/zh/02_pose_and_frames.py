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
# [English](../02_pose_and_frames.ipynb) · **中文**

# %% [markdown]
# # 2 · 位姿与坐标系
#
# **学习目标。** 学完本章，你能够
#
# 1. 把一个位姿（pose）写成位置 + 四元数、旋转矩阵加位置，以及 4x4 齐次变换这几种形式，并在它们之间无损地相互转换；
# 2. 说出机械臂的各个坐标系（世界、基座、关节坐标系、工具坐标系），从 MuJoCo 中读出每一个，并指出工具的哪根轴是接近方向；
# 3. 分清初学者常混淆的三种“位置”：关节角、TCP 位置和目标位置；
# 4. 用 $p_B = T_{world,B}^{-1}\, T_{world,A}\, p_A$ 在坐标系之间变换点，包括机器人基座不在世界原点的情形，并说明忘记基座会带来多大误差。
#
# 三个数说明刚体在**哪里**（位置，单位 m），另外三个数说明它**转成了什么方向**（姿态）；两者合起来就是它的**位姿**。“夹爪在哪里？”和“它该去哪里？”都是关于位姿的问题，也都离不开这些数值所在的坐标系。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import numpy as np

import armbook  # noqa: F401  (first: it picks MuJoCo's OpenGL backend before mujoco is imported)
import mujoco
# Built on armbook.frames, armbook.so3, armbook.base (this chapter's concept modules)
from armbook.base import MovableBase, load_with_sites
from armbook.frames import (body_pose, change_frame, format_matrix, format_vector, invert_transform,
                            joint_frames, make_transform, site_pose, transform_point, xyz_yaw_transform)
from armbook.models import load, site_id
from armbook.so3 import mat_to_axis_angle, mat_to_quat, normalize_quat, quat_to_mat, rot_axis, rot_x, rot_y
from armbook.studies.ch02_pose_and_frames import HOVER_KEYFRAME, PICK_POS_BASE
from armbook.exercises.ch02_pose_and_frames import EXERCISE_2_1, EXERCISE_2_2, check_exercise_2_1, check_exercise_2_2

# %% [markdown]
# ## 一个位姿，四种写法
#
# 原章节把位姿写成位置加四元数（quaternion）：`position = [0.3, 0.1, 0.5]`，`orientation = [0.7071, 0, 0.7071, 0]`，采用 MuJoCo 和 armbook 所用的 $(w, x, y, z)$ 顺序。（注意顺序：ROS 消息和 scipy 的 `Rotation.as_quat` 把 $w$ 放在*最后*，即 $(x, y, z, w)$。）单位四元数 $(\cos\frac{\theta}{2},\, \sin\frac{\theta}{2}\,\hat a)$ 表示绕单位轴 $\hat a$ 转过角度 $\theta$，所以这个四元数应当是绕 $Y$ 轴转四分之一圈。但辅助函数拒绝接受它：

# %%
p = np.array([0.3, 0.1, 0.5])
quat_printed = np.array([0.7071, 0.0, 0.7071, 0.0])
try:
    quat_to_mat(quat_printed)
except ValueError as err:
    print("ValueError:", err)

# %% [markdown]
# $\frac{1}{\sqrt 2}$ 只保留四位小数，会使范数偏差约 $10^{-5}$；而不是单位长度的四元数在旋转的同时还会缩放被旋转的向量。辅助函数按 $10^{-6}$ 的精度检查。这里意图很明确，所以先把它归一化，再看这个位姿的旋转矩阵形式、轴角形式（一根轴和绕它转过的角度），以及合成一个 4x4 变换的形式：

# %%
quat = normalize_quat(quat_printed)
R = quat_to_mat(quat)
axis, angle = mat_to_axis_angle(R)
T = make_transform(R, p)
print("position p [m]           ", format_vector(p))
print("quaternion (w, x, y, z)  ", format_vector(quat, 6))
print(f"axis, angle              {format_vector(axis)}, {np.degrees(angle):.4f} deg")
print("rotation matrix R\n" + format_matrix(R, indent="  "))
print("transform T = [[R, p], [0, 1]]\n" + format_matrix(T, indent="  "))
print(f"largest difference from rot_y(90 deg): {np.abs(R - rot_y(np.pi / 2)).max():.1e}")

# %% [markdown]
# $R$ 的各列就是物体自身的坐标轴在世界坐标系中的表示：它的 $x$ 轴现在指向世界 $-Z$，$z$ 轴指向世界 $+X$。$T$ 的最后一列是位置。
#
# 每种形式都恰好含有三个姿态自由度（四元数 4 个数加 1 个约束，$R$ 9 个数加 6 个约束）；之所以使用这些冗余形式，是因为它们便于复合，而且不会像三个角那样在 $\pm 180°$ 处发生跳变。小结之后的深入探讨表明，这些转换没有任何损失。
#
# ## 机械臂的坐标系
#
# **坐标系**（frame）由一个原点和三根互相垂直的坐标轴组成。`models/arm6.xml` 中的机械臂从地面向外依次有这些坐标系：
#
# ```
# 世界坐标系             固定在地面上，Z 轴向上
#  └─ 基座坐标系         固定在机器人底座上（body "base"）
#      └─ 关节坐标系     每个关节一个，随各自的关节转动（body link1 .. link6）
#          └─ 工具坐标系 固定在夹爪上，原点在 TCP（site "end_effector"）
# ```
#
# 调用 `mj_kinematics` 之后，MuJoCo 保存了每个 body 坐标系在**世界**坐标系中的位姿：`data.xpos[i]`、`data.xmat[i]`（9 个数）和 `data.xquat[i]`；site（标记点）则有 `data.site_xpos` 和 `data.site_xmat`。`body_pose` 和 `site_pose` 按名称读取它们。下面是工具竖直向下、悬停在本章抓取点上方时的情形：

# %%
model, data = load("arm6")
ee = site_id(model, "end_effector")
mujoco.mj_resetDataKeyframe(model, data, model.key(HOVER_KEYFRAME).id)  # a named pose stored in the MJCF file
q = data.qpos[:6].copy()
mujoco.mj_kinematics(model, data)
base_i = model.body("base").id
print("base:  xpos", format_vector(data.xpos[base_i]), " xquat", format_vector(data.xquat[base_i], 4))
print("tool:  site_xpos", format_vector(data.site_xpos[ee]))
print("       site_xmat\n" + format_matrix(data.site_xmat[ee].reshape(3, 3), indent="         "))

# %% [markdown]
# 这里基座坐标系与世界坐标系重合（底座位于原点，没有转动），所以原章节才会说 $T_{world,base}$ “通常”是单位矩阵。
#
# ### 工具坐标系：哪根轴指向工件？
#
# 工具坐标系的第一列，即它的 $x$ 轴，是世界 $+Z$，尽管工具指向地面：arm6 的工具**沿自身的 $-x$ 轴接近工件**（`models/arm6.xml` 在 `link6` 处写着“the tool points along -X of this body”，而 `end_effector` 这个 site 没有再加旋转）。计算一下：从腕部中心（`link6` 的原点）到 TCP 的方向，在工具坐标系中表示为：

# %%
T_world_tool = site_pose(model, data, "end_effector").T
wrist_to_tcp = T_world_tool[:3, :3].T @ (T_world_tool[:3, 3] - body_pose(model, data, "link6").p)
print("wrist centre -> TCP in tool coordinates:", format_vector(wrist_to_tcp / np.linalg.norm(wrist_to_tcp)))
print("approach axis -x of the tool, in the world:", format_vector(-T_world_tool[:3, 0]))
R_target_z = rot_x(np.pi)                 # "tool pointing down" for a +z-approach tool: its z along world -Z
R_target_arm6 = R_target_z @ rot_y(np.pi / 2)  # the same target for arm6: x_arm6 = -z, y the same, z_arm6 = x
print("target written for a +z tool, used on arm6: its -x points along", format_vector(-R_target_z[:, 0]))
print("converted with rot_y(90 deg):              its -x points along", format_vector(-R_target_arm6[:, 0]))

# %% [markdown]
# 许多机器人则用 **$+z$**：ROS-Industrial 的法兰坐标系 `tool0` 和 ISO 9787 的机械接口坐标系都让 $z$ 轴从法兰指向外侧、朝向工件。只要写目标姿态，这一点就很重要。对 arm6 而言，“工具竖直向下”是**第一**列为 $(0, 0, 1)$ 的 $R_{world,tool}$（这样 $-x$ 朝下），而不是第三列为 $(0, 0, -1)$。从 $+z$ 机器人照搬过来的目标姿态，必须再乘上两种约定之间的固定旋转，$R_{arm6} = R_{+z}\, R_y(90°)$；如果原样使用，arm6 的工具会指向侧面，正如上面第三行所示。沿工具方向的偏移也是如此（见下文场景 2）。
#
# ### 关节坐标系随关节运动
#
# 旋转关节（hinge）转动它所在的 body，所以 body 的坐标系就是关节坐标系；`data.xanchor` 和 `data.xaxis` 给出每根关节轴在世界坐标系中的位置和方向：

# %%
J = [f"j{k}" for k in range(1, 7)]
for f in joint_frames(model, data, J):
    print(f"{f.joint} turns {f.body}: frame origin {format_vector(f.pose.p)} m, axis {format_vector(f.axis)}")

# %% [markdown]
# 把肩关节 `j2` 转动 30°：它之前的坐标系毫无变化，它自己的坐标系绕其轴转动而原点不动，它之后的每个坐标系都被一起带动：

# %%
before = {f.joint: f.pose for f in joint_frames(model, data, J)} | {"tool": site_pose(model, data, "end_effector")}
data.qpos[1] += np.radians(30)
mujoco.mj_kinematics(model, data)
after = {f.joint: f.pose for f in joint_frames(model, data, J)} | {"tool": site_pose(model, data, "end_effector")}
for name in before:
    moved = np.linalg.norm(after[name].p - before[name].p)
    turned = np.degrees(mat_to_axis_angle(before[name].R.T @ after[name].R)[1])
    print(f"{name:>4} frame: origin moved {moved:.3f} m, turned {turned:5.1f} deg")
data.qpos[:6] = q
mujoco.mj_kinematics(model, data)

# %% [markdown]
# 这就是正运动学（forward kinematics）：每个坐标系等于其父坐标系乘以一个固定偏移，再乘以其关节的运动。例如，工具坐标系就是 link6 坐标系乘以 `end_effector` 这个 site 在其中的固定偏移（`model.site_pos`、`model.site_quat`）：

# %%
T_world_link6 = body_pose(model, data, "link6").T
T_link6_tool = make_transform(quat_to_mat(model.site_quat[ee]), model.site_pos[ee])
T_world_tool = site_pose(model, data, "end_effector").T
print("T_link6_tool (fixed by the model)\n" + format_matrix(T_link6_tool, indent="  "))
print(f"|T_world_link6 @ T_link6_tool - T_world_tool| = {np.abs(T_world_link6 @ T_link6_tool - T_world_tool).max():.1e}")

# %% [markdown]
# ## 三种并不相同的“位置”
#
# 原章节提醒说，初学者常把三种都被笼统地叫作“位置”的东西混为一谈。下面以上面的构型为例列出它们，并以本章的抓取点作为目标：

# %%
p_tcp = data.site_xpos[ee]
p_target = np.array(PICK_POS_BASE)  # the base is at the origin here, so base = world coordinates
rows = [("joint angles q", "data.qpos[:6]   (encoders)", "deg", format_vector(np.degrees(data.qpos[:6]), 1)),
        ("TCP position", "data.site_xpos  (computed by FK)", "m", format_vector(p_tcp)),
        ("target position", "your choice     (the pick point)", "m", format_vector(p_target))]
print(f"{'quantity':<16} {'where it comes from':<33} {'unit':<5} value")
for row in rows:
    print(f"{row[0]:<16} {row[1]:<33} {row[2]:<5} {row[3]}")
print(f"TCP to target: {np.linalg.norm(p_target - p_tcp):.3f} m")

# %% [markdown]
# * **关节角**是机器人*感知*到的量：每个关节一个数（rad），由编码器读出。它们属于关节空间，而不在实际的房间里。
# * **TCP 位置**是由关节角*计算*出来的：三个以米为单位的数，写在某个坐标系中。$q$ 改变时它会变；$q$ 不变而基座移动时，它也会变。
# * **目标**是你*想要*的位置。在逆运动学（inverse kinematics）求解器找到使 TCP 到达目标的 $q$ 之前，没有什么能让两者相等；这里夹爪悬停在目标上方约 0.3 m 处。
#
# 把它们混为一谈，会导致单位错误（拿弧度和米比较）或位置错误（把基座坐标系中的目标交给世界坐标系下的控制器），这正是本章其余部分的主题。
#
# ## 基座不在原点
#
# 真实的机器人安装在桌子、导轨或移动平台上，所以 $T_{world,base}$ 很少是单位矩阵。底座与世界的固连位置，由编译后模型中机械臂**根 body**（父级是 world 的那个 body）的两个数组 `model.body_pos` 和 `model.body_quat` 给出；`MovableBase` 写入这两个数组，`mj_kinematics` 便会带着整条机械臂一起移动，而 $q$ 保持不变。加载机械臂时额外添加了两个标记用的 site，让 MuJoCo 算出我们将要手工变换的点：`pick` 位于基座上本章的抓取点处，`tool_tip` 位于沿工具接近轴（$-x$）超出 TCP 0.05 m 处。

# %%
p_pick_base = np.array(PICK_POS_BASE)
p_tip_tool = np.array([-0.05, 0.0, 0.0])  # 5 cm along the tool's approach axis (-x of the tool frame)
model, data = load_with_sites("arm6", {"pick": ("base", p_pick_base),
                                       "tool_tip": ("link6", transform_point(T_link6_tool, p_tip_tool))})
data.qpos[:6] = q
base = MovableBase(model)
print(f"root body: {base.name!r}; at home T_world_base is the identity: {np.array_equal(base.T_world_base, np.eye(4))}")
base.reset(data)
T_base_tool = site_pose(model, data, "end_effector").T  # FK with the base at the origin: the robot's own view

T_world_base = xyz_yaw_transform(0.30, -0.20, 0.0, np.radians(40))
base.place(T_world_base, data)
print("T_world_base (moved 0.30 m in x, -0.20 m in y, turned 40 deg about Z)\n" + format_matrix(T_world_base, indent="  "))
print(f"MuJoCo's base frame afterwards: position error {np.abs(body_pose(model, data, 'base').p - T_world_base[:3, 3]).max():.1e} m, "
      f"rotation error {np.abs(body_pose(model, data, 'base').R - T_world_base[:3, :3]).max():.1e}")
print("q is unchanged:", np.array_equal(data.qpos[:6], q), "; the TCP in the world moved to", format_vector(data.site_xpos[site_id(model, 'end_effector')]))

# %% [markdown]
# 现在，原章节的三个场景就有了出错的可能。
#
# ### 场景 1：把世界坐标系中的点转到基座坐标系
#
# MuJoCo（或相机）报告的是世界坐标系中的位置，而控制器以其基座坐标系思考：$p_{base} = T_{world,base}^{-1}\, p_{world}$。用 TCP 检验：它的基座坐标就是基座位于原点时正运动学给出的结果。

# %%
ee = site_id(model, "end_effector")
p_world = data.site_xpos[ee]
p_base = transform_point(invert_transform(T_world_base), p_world)
print("TCP in world coordinates         ", format_vector(p_world), "m")
print("TCP in base coordinates          ", format_vector(p_base), "m")
print(f"agreement with FK at the origin:  {np.linalg.norm(p_base - T_base_tool[:3, 3]):.1e} m")
print(f"error if the base is ignored:     {np.linalg.norm(p_world - T_base_tool[:3, 3]):.3f} m")

# %% [markdown]
# ### 场景 2：工具坐标系中的偏移，在世界坐标系中的表示
#
# 沿接近轴 5 cm 处的工具尖端是工具坐标系中的一个固定点，对这个夹爪而言 $p_{tool} = (-0.05, 0, 0)$ m，且 $p_{world} = T_{world,tool}\, p_{tool}$；MuJoCo 的 `tool_tip` site 用来检验。有两种常见错法：在世界坐标轴上直接加偏移，以及照搬原章节为 $+z$ 接近方向的工具写的 $(0, 0, 0.05)$：

# %%
T_world_tool = site_pose(model, data, "end_effector").T
p_tip_world = transform_point(T_world_tool, p_tip_tool)
p_tip_mujoco = data.site_xpos[site_id(model, "tool_tip")]
print("tool tip in world coordinates    ", format_vector(p_tip_world), "m")
print(f"agreement with MuJoCo's site:     {np.linalg.norm(p_tip_world - p_tip_mujoco):.1e} m")
print(f"error if the offset is added in world axes:   {np.linalg.norm(T_world_tool[:3, 3] + p_tip_tool - p_tip_mujoco):.3f} m")
print(f"error with the chapter's offset (0, 0, 0.05): {np.linalg.norm(transform_point(T_world_tool, [0, 0, 0.05]) - p_tip_mujoco):.3f} m")

# %% [markdown]
# 两种错误都把尖端朝与正确方向垂直的方向移动了 5 cm，所以都偏离 $\sqrt{0.05^2 + 0.05^2} \approx 0.071$ m：这里的接近轴是世界 $-Z$ 而不是世界 $-X$，而工具的 $z$ 轴是水平的，所以“(0, 0, 0.05)”落在了 TCP 的旁边。
#
# ### 场景 3：把抓取点从基座坐标系转到世界坐标系
#
# 抓取点通常在基座坐标系中示教，这样机器人随工作单元一起移动时，它们依然有效。要把它与 MuJoCo 报告的结果比较，就得把它转到世界坐标系：$p_{world} = T_{world,base}\, p_{base}$，这里用的是原章节的 $p_{base} = (-0.18, -0.30, 0.02)$ m：

# %%
p_pick_world = transform_point(T_world_base, p_pick_base)
p_pick_mujoco = data.site_xpos[site_id(model, "pick")]
print(f"pick point: {format_vector(p_pick_base)} m in base coordinates, {np.hypot(*p_pick_base[:2]):.3f} m from the J1 axis")
print("pick point in world coordinates  ", format_vector(p_pick_world), "m")
print(f"agreement with MuJoCo's site:     {np.linalg.norm(p_pick_world - p_pick_mujoco):.1e} m")
print(f"error if the base is ignored:     {np.linalg.norm(p_pick_base - p_pick_mujoco):.3f} m")

# %% [markdown]
# 偏差超过半米：抓到的是空气而不是物块。误差随基座偏移增大，也随点到基座的距离增大，因为旋转会把远处的点甩得更远：单是 40° 的转动，就会让距轴 0.35 m 的抓取点移动 $2 \cdot 0.35 \sin 20° \approx 0.24$ m：

# %%
for label, T in [("moved only", xyz_yaw_transform(0.30, -0.20)), ("turned only", xyz_yaw_transform(0, 0, 0, np.radians(40))),
                 ("moved and turned", T_world_base)]:
    print(f"{label:>17}: ignoring the base misplaces the pick point by {np.linalg.norm(transform_point(T, p_pick_base) - p_pick_base):.3f} m")

# %% [markdown]
# ## 一般规则
#
# 三个场景其实是同一条规则。在坐标系 A 中已知的点，用 $T_{world,A}$ 变换到世界坐标系，再用 $T_{world,B}^{-1} = T_{B,world}$ 从世界坐标系变换到坐标系 B：
#
# $$p_B = T_{world,B}^{-1}\; T_{world,A}\; p_A = T_{B,A}\, p_A .$$
#
# 看下标：相邻的下标相消（$T_{B,world}\,T_{world,A} = T_{B,A}$），这是检查一串变换顺序是否正确的快捷方法。场景 1 是 A = world，场景 3 是 B = world，场景 2 是 A = tool、B = world。（原章节的助记口诀把乘积写反了；小结之后的深入探讨说明了它为什么不成立。）

# %% [markdown]
# ## 练习 2.1：串联两个变换
#
# 基座位于 $(0.6, -0.4, 0.1)$ m，绕 $Z$ 轴转了 30°（`EXERCISE_2_1["T_world_base"]`）。在基座自身的坐标系中，工具位于 $(0.25, 0.15, 0.35)$ m，指向下方（`EXERCISE_2_1["T_base_tool"]`）。求 $T_{world,tool}$，即工具在世界坐标系中的位姿。单元格中预存的答案是一次典型的初次尝试：先看检查器的反馈，再修改答案并重新运行该单元格。
#
# <details><summary>提示</summary>
#
# 把下标写出来：哪种乘法能让相邻下标相消，并使 `world` 留在左边、`tool` 留在右边？
#
# </details>
#
# <details><summary>参考答案</summary>
#
# $T_{world,tool} = T_{world,base}\, T_{base,tool}$：内侧的下标（base, base）相消。反过来的乘积没有意义（相当于在工具坐标中施加基座位姿），其元素最多相差 0.5。
#
# ```python
# my_T_world_tool = EXERCISE_2_1["T_world_base"] @ EXERCISE_2_1["T_base_tool"]
# ```
#
# </details>

# %%
my_T_world_tool = EXERCISE_2_1["T_base_tool"] @ EXERCISE_2_1["T_world_base"]
print(check_exercise_2_1(my_T_world_tool))

# %% [markdown]
# ## 实时演示：平移和转动基座
#
# 滑块可以让基座沿 $x$ 和 $y$ 平移、绕 $Z$ 转动，还可以转动关节 `j1`。细长箭头是世界坐标系，粗箭头是基座坐标系，短箭头是工具坐标系（$x$ 红、$y$ 绿、$z$ 蓝）；黄色小球是在基座坐标系中定义的抓取点，红色方块是固定在世界中的物块。读数中，抓取点的基座坐标始终不变，而它的世界坐标会变。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.frames import base_frames_explorer

explorer = base_frames_explorer()
explorer.offline("yaw", np.linspace(-180, 180, 25), title="Turn the base about Z (pick point fixed in the base frame)")
explorer.offline("x", np.linspace(-0.4, 0.4, 21), title="Slide the base along world X")
explorer

# %% [markdown]
# ## 练习 2.2：来自 ROS 消息的基座位姿
#
# 一个定位节点按 ROS 的方式报告机器人的基座位姿：位置 `EXERCISE_2_2["p_world_base"]` $= (1.2, 0.5, 0)$ m，姿态 `EXERCISE_2_2["quat_xyzw"]` $= (0, 0, 0.5, 0.8660254)$，按 $(x, y, z, w)$ 顺序。有一个点在基座坐标系中位于 `EXERCISE_2_2["p_base"]` $= (0.4, -0.1, 0.3)$ m。它在世界坐标系中的位置是多少（m）？单元格中预存的答案是一次典型的初次尝试：先看检查器的反馈，再修改答案并重新运行该单元格。
#
# <details><summary>提示</summary>
#
# `quat_to_mat` 期望的是哪种顺序？$(0, 0, \sin 30°, \cos 30°)$ 表示的是哪种转动？
#
# </details>
#
# <details><summary>参考答案</summary>
#
# armbook（与 MuJoCo 一样）要求 $(w, x, y, z)$，所以先调整顺序：$(0.8660254, 0, 0, 0.5)$，即绕 $Z$ 轴转 60°。于是 $p_{world} = T_{world,base}\, p_{base} \approx (1.4866, 0.7964, 0.3)$ m。如果按错误的顺序传入，同样的四个数会被悄无声息地解读为绕一根偏向 $Z$ 的轴转半圈。
#
# ```python
# x, y, z, w = ros["quat_xyzw"]
# T_world_base_ros = make_transform(quat_to_mat([w, x, y, z]), ros["p_world_base"])
# my_p_world = transform_point(T_world_base_ros, ros["p_base"])
# ```
#
# </details>

# %%
ros = EXERCISE_2_2  # the base pose as the ROS message gives it, and the point in the base frame
T_world_base_ros = make_transform(quat_to_mat(ros["quat_xyzw"]), ros["p_world_base"])
my_p_world = transform_point(T_world_base_ros, ros["p_base"])
print(check_exercise_2_2(my_p_world))

# %% [markdown]
# ## 自我检测
#
# 1. 一个四元数打印为 $(0.7071, 0.7071, 0, 0)$。它表示什么姿态？为什么 `quat_to_mat` 拒绝接受这样写的它？
# 2. MuJoCo 的哪三个数组给出 body 的位姿，哪两个给出 site 的位姿？它们在哪个坐标系中？
# 3. 基座位于 $(1, 0, 0)$ m，绕 $Z$ 轴转了 90°。一个点的基座坐标为 $(0.5, 0, 0)$ m。它的世界坐标是多少？
# 4. 已知 $T_{world,camera}$ 和物体在相机坐标系中的位置 $p_{camera}$。写出物体在基座坐标系中的位置。
# 5. 机器人被固定到一张新桌子上前后，编码器报告的 $q$ 相同。$q$、TCP 的世界位置和 TCP 的基座位置中，哪些变了？
#
# <details><summary>答案</summary>
#
# 1. 绕 $X$ 轴转四分之一圈（90°）：$\cos 45° = \sin 45° \approx 0.7071$。它的范数是 0.99999，达不到辅助函数要求的精确到 $10^{-6}$ 的 1；先把它归一化。
# 2. body：`data.xpos`、`data.xmat`（或 `data.xquat`）；site：`data.site_xpos`、`data.site_xmat`。它们都在世界坐标系中，在 `mj_kinematics`/`mj_forward` 之后有效。
# 3. 基座的 $x$ 轴指向世界 $+Y$，所以 $p_{world} = (1, 0, 0) + (0, 0.5, 0) = (1, 0.5, 0)$ m。
# 4. $p_{base} = T_{world,base}^{-1}\, T_{world,camera}\, p_{camera}$。
# 5. 只有 TCP 的世界位置变了。$q$ 是编码器测量的量，而 TCP 的基座位置只取决于 $q$。
#
# </details>
#
# ## 小结
#
# * 位姿由六个独立的数确定，可以存为位置 + 单位四元数、$(R, p)$，或 $T = [[R, p], [0, 1]]$。MuJoCo 的四元数是 $(w, x, y, z)$；ROS 和 scipy 写作 $(x, y, z, w)$。
# * 机械臂的坐标系依次为世界 → 基座 → 关节坐标系 → 工具（TCP）；MuJoCo 把它们全部以世界坐标给出（`data.xpos/xmat/xquat`、`data.site_xpos/site_xmat`）。
# * arm6 的工具沿自身的 $-x$ 轴接近工件，而 `tool0`/ISO 9787 的工具用 $+z$：按一种约定写的目标姿态或工具偏移，必须转换后才能用于另一种约定。
# * 关节角（感知得到，rad）、TCP 位置（计算得到，m，在某个坐标系中）和目标（期望的，m，在某个坐标系中）是三种不同的东西。
# * $T_{a,b}$ 是坐标系 b 在坐标系 a 中的位姿；相邻下标一致时变换才能串联，$p_B = T_{world,B}^{-1}\, T_{world,A}\, p_A$ 可以在任意坐标系之间变换点。忘记基座已经移动，会让抓取点偏差超过半米。

# %% [markdown]
# ## 深入探讨：无损的转换
#
# *位姿的各种形式之间究竟如何相互转换，包括在棘手的半圈转动附近；本书其余部分不依赖本节。*
#
# 来回转换必须没有损失。在一千个随机姿态上检验，另外加上一百个与半圈转动相差不到 $10^{-9}$ rad 的姿态（此时四元数的 $w$ 为零，粗心的转换会除以它）：

# %%
rng = np.random.default_rng(2)
rotations = [quat_to_mat(normalize_quat(v)) for v in rng.normal(size=(1000, 4))]
rotations += [rot_axis(a, np.pi - 1e-9 * rng.uniform()) for a in rng.normal(size=(100, 3))]
mat_quat_mat = max(np.abs(quat_to_mat(mat_to_quat(R)) - R).max() for R in rotations)
quat_mat_quat = max(min(np.abs(mat_to_quat(quat_to_mat(q)) - s * q).max() for s in (1, -1))
                    for q in map(mat_to_quat, rotations))
inverse = max(np.abs(invert_transform(make_transform(R, v)) @ make_transform(R, v) - np.eye(4)).max()
              for R, v in zip(rotations, rng.uniform(-1, 1, size=(len(rotations), 3))))
print(f"{len(rotations)} rotations: R -> quat -> R error {mat_quat_mat:.1e}, quat -> R -> quat error {quat_mat_quat:.1e}, "
      f"T^-1 T - I error {inverse:.1e}")
print("q and -q give the same matrix:", np.allclose(quat_to_mat(quat), quat_to_mat(-quat), atol=1e-15))

# %% [markdown]
# 四元数的比较允许符号翻转：$q$ 和 $-q$ 表示同一个姿态（绕 $\hat a$ 转 $\theta$ 等于绕 $-\hat a$ 转 $360° - \theta$），所以 `mat_to_quat` 选取 $w \ge 0$ 的那个；恰好转半圈时，两种符号都对。

# %% [markdown]
# ## 深入探讨：原章节的助记口诀
#
# *为什么原章节关于坐标系变换的记忆口诀在本书的下标约定下不成立；本书其余部分不依赖本节。*
#
# 原章节把这条规则写成 $T_{world,B}\, T_{world,A}^{-1}\, p_A$（“目标坐标系的变换乘以源坐标系变换的逆”），其中 $T_{world,X}$ 与它自己的场景 1 一样，是坐标系 X 在世界中的位姿。在用基座坐标系表示的工具尖端上试一试这两种写法，MuJoCo 的数值给出了正确答案：

# %%
p_tip_base_truth = transform_point(invert_transform(T_world_base), p_tip_mujoco)
p_tip_base = change_frame(p_tip_tool, T_world_tool, T_world_base)
p_mnemonic = transform_point(T_world_base @ invert_transform(T_world_tool), p_tip_tool)
print("tool tip in base coordinates      ", format_vector(p_tip_base), "m")
print(f"rule p_B = T_world_B^-1 T_world_A p_A: error {np.linalg.norm(p_tip_base - p_tip_base_truth):.1e} m")
print(f"the chapter's mnemonic as written:     error {np.linalg.norm(p_mnemonic - p_tip_base_truth):.3f} m")

# %% [markdown]
# 照原样印出的口诀，只有在它的 $T$ 表示相反含义（坐标系中的世界，而不是世界中的坐标系）时才成立，而这与该章自己的场景 1 相矛盾。按照本书的下标约定，根本不需要死记：写出坐标系，让相邻下标相消即可。

# %% [markdown]
# ## 深入探讨：大量随机基座
#
# *检验这串变换对任意基座都恰好等于 MuJoCo 的计算结果；本书其余部分不依赖本节。*
#
# 一个基座位姿的吻合可能只是巧合。这个结论是普遍的：对任意基座位姿和任意 $q$，工具的世界位姿等于基座位姿乘以基座位于原点时正运动学给出的工具位姿，$T_{world,tool} = T_{world,base}\, T_{base,tool}(q)$。在 300 个随机基座（任意姿态，距原点 1 m 以内）和关节限位内的随机关节值上检验：

# %%
rng = np.random.default_rng(7)
lo, hi = model.jnt_range[:6].T
worst_p = worst_R = 0.0
for _ in range(300):
    data.qpos[:6] = rng.uniform(lo, hi)
    base.reset(data)
    T_base_tool = site_pose(model, data, "end_effector").T
    T_world_base = make_transform(quat_to_mat(normalize_quat(rng.normal(size=4))), rng.uniform(-1, 1, 3))
    base.place(T_world_base, data)
    error = np.abs(T_world_base @ T_base_tool - site_pose(model, data, "end_effector").T)
    worst_p, worst_R = max(worst_p, error[:3, 3].max()), max(worst_R, error[:3, :3].max())
print(f"largest difference from MuJoCo over 300 bases: position {worst_p:.1e} m, rotation matrix entries {worst_R:.1e}")

# %% [markdown]
# 这些差异只是 float64 最后一位上的几个单位（对接近 1 的数约为 $2 \cdot 10^{-16}$）：这串变换*就是* MuJoCo 的计算，仅有舍入误差。
