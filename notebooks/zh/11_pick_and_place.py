# ---
# jupyter:
#   jupytext:
#     cell_metadata_filter: -all
#     formats: ipynb,py:percent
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
# [English](../11_pick_and_place.ipynb) · **中文**

# %% [markdown]
# # 11 · 抓取与放置
#
# **学习目标。** 学完本章，你能够
#
# 1. 根据方块的位置和它要去的地方，推导出一次抓取与放置的各个关键位姿（预抓取、抓取、抬起、搬运、预放置、放置、撤离）；
# 2. 为每个关键位姿选定一个逆运动学解，并解释为什么由直线相连的位姿必须共用同一个手臂分支；
# 3. 由工具直线（位置沿直线、旋转用 slerp）和关节空间运动拼出一条路径，并安排好时间，让它平缓地起步和停下；
# 4. 通过关节角、工具速度、σ_min 和到限位的距离来解读一条规划好的路径；
# 5. 在 MuJoCo 的物理仿真上运行这个计划，由伺服、接触和摩擦来完成工作，并根据测得的数值分辨一次运行是好是坏。
#
# 到目前为止都是运动学：把关节值写进 `qpos`，再把位姿读回来。本章把各个部分拼到一个需要全部用上的任务里。场景就是第 1 章见过的那个：带两指夹爪的 arm6，以及桌上一个 4 cm 的方块。机械臂用第 8 章的求解器做规划，避开第 7 章的奇异位形，在可能的地方使用第 9 章的零空间偏置，然后在物理仿真上*真正*完成任务：手指夹紧方块，摩擦力带着它走，重力把它放下。没有任何东西是瞬移过去的。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import math

import numpy as np

# Built on armbook.grasp, armbook.trajectory, armbook.motion_plan, armbook.physics (this chapter's concept modules)
from armbook.arm import ArmState
from armbook.grasp import BLOCK_HALF, GRASP_ABOVE_CENTRE, BlockTask, grasp_yaws, key_poses, top_down_rotation
from armbook.motion_plan import SIGMA_MIN_SAFE, PickPlacePlanner, path_profile
from armbook.physics import GRASP_SETTINGS, Simulation, hold_interval
from armbook.trajectory import PEAK_SPEED_FACTOR, minimum_jerk, pose_line

sim = Simulation.load()          # arm6 with the contact settings a grasp needs (see below)
model = sim.model
arm = ArmState(model)            # the chain j1..j6 to the site end_effector, with its own MjData
arm.go_to_keyframe("home")       # the pose of chapter 1's explorer; the arm starts every task here
planner = PickPlacePlanner(arm)  # closed-form IK, the DLS solver and the limits of this arm
print(f"nq = {model.nq}, nv = {model.nv}, nu = {model.nu} (actuators: "
      f"{', '.join(model.actuator(k).name for k in range(model.nu))})")

# %% [markdown]
# 状态共有十五个数：六个手臂关节、两个手指滑动关节，以及方块的自由关节（三个表示位置，四个表示其四元数）；由于四元数的缘故，速度少一个。八个位置伺服驱动手臂和手指。位置伺服用刚度为 `kp` 的弹簧把关节推向指令值 `ctrl`；手臂的连杆做了重力补偿（`gravcomp="1"`），所以伺服能保持一个位姿而不下垂。运行期间我们从不写 `qpos`：只设置 `ctrl`，让 `mj_step` 推动整个世界。

# %% [markdown]
# ## 由方块的位姿得到关键位姿
#
# arm6 的工具沿其 TCP 坐标系的 $-x$ 方向，手指沿 $\pm y$ 闭合。要从上方抓取方块，工具竖直朝下，手指正对方块的两个侧面：
#
# $$R_{world,tcp}(\psi) = \begin{bmatrix} 0 & \cos\psi & -\sin\psi \\ 0 & \sin\psi & \cos\psi \\ 1 & 0 & 0 \end{bmatrix},$$
#
# 其中 $\psi$ 是方块的偏航角。各列是 TCP 坐标轴在世界坐标系中的表示：$x$ 朝上（于是工具方向 $-x$ 朝下），$y$ 是闭合方向，$z = x \times y$。立方体每转四分之一圈看起来都一样，所以 $\psi$、$\psi \pm 90°$ 和 $\psi + 180°$ 都能同样好地夹住它；对机械臂来说，这是四种不同的工具滚转，规划器可以挑关节最喜欢的那一个。
#
# 各关键位姿在方块上方和放置目标上方依次叠放：

# %%
task = BlockTask(block_xy=(-0.30, 0.15), block_yaw=math.radians(20.0), place_xy=(-0.10, -0.38))
poses = key_poses(task, grasp_yaw=task.block_yaw, place_yaw=0.0)
for name, T in poses.items():
    tool = -T[:3, 0] + 0.0  # the direction the tool points (+ 0.0: no "-0")
    print(f"{name:<10} TCP at ({T[0, 3]:+.3f}, {T[1, 3]:+.3f}, {T[2, 3]:.3f}) m, tool pointing ({tool[0]:+.0f}, {tool[1]:+.0f}, {tool[2]:+.0f})")
print(f"the four grasp yaws for a block at 20 deg: {np.round(np.degrees(grasp_yaws(task.block_yaw)), 1)} deg")

# %% [markdown]
# 抓取高度并不是方块的中心。TCP 位于两个指垫之间，比指垫尖端高半个指垫长度，所以规划器在方块中心稍上方抓取，尖端正好停在桌面之上（练习 11.1 请你算出具体高多少）。接近和抬起都是竖直的：夹爪张开着从方块正上方下来，抓着方块竖直离开。
#
# ## 每个关键位姿一个构型
#
# 对这台带球面腕的机械臂，第 8 章的闭式解给出某个位姿的全部解。对预抓取位姿：

# %%
answers = planner.ik.solve(poses["pre_grasp"])
print(answers)

# %% [markdown]
# 规划器只保留第 8 章规则所允许的解：**在关节限位之内**，**远离奇异位形**（第 7 章 6 × 6 雅可比矩阵的 σ_min 至少为 `SIGMA_MIN_SAFE`），并且**最接近**机械臂当前所处的构型。
#
# 还有一条规则来自路径本身。预抓取、抓取和抬起由直线相连，搬运、预放置、放置和撤离也是如此。沿工具直线运动时，关节只做微小而连续的变化；它不可能在途中把机械臂从“肘部朝上”变成“肘部朝下”，因为两者之间的每个构型对应的都是不同的工具位姿（各分支只在奇异位形处相交）。所以同一组内的位姿必须全部在**同一个分支**上求解。规划器尝试每一个分支，以及四种抓取偏航角中的每一种，保留关节运动最少的组合：

# %%
plan = planner.plan(task)
print(plan.message)
print(f"σ_min must be at least {SIGMA_MIN_SAFE}; grasp yaw {math.degrees(plan.grasp_yaw):.0f} deg, "
      f"place yaw {math.degrees(plan.place_yaw):.0f} deg")
for name, q in plan.key_q.items():
    print(f"  {name:<10} q = {np.round(np.degrees(q), 1)} deg, σ_min = {planner.sigma_min_at(q):.3f}")

# %% [markdown]
# ## 直线与一段长距离运动
#
# 在各关键构型之间，规划器构造两种运动。
#
# **直线**用于接近、抬起和下降，这些时候工具不能横向摆动撞到方块。位置沿直线变化，$p(s) = p_a + s\,(p_b - p_a)$，旋转则以恒定速率绕一根固定轴转动，即 SO(3) 上的 *slerp*：
#
# $$R(s) = R_a \exp\!\big(s \log(R_a^\top R_b)\big),$$
#
# 它由第 2 章的 SO(3) 对数与指数映射构成。每条直线被切分成若干路径点，第 8 章的 DLS 求解器逐个跟踪，每次求解都从上一个解出发，并在每一步加上第 9 章的投影居中偏置：$\Delta q = \Delta q_{DLS} + N b$。
#
# **关节空间运动**用于从方块上方到目标上方的长距离搬运：$q(s) = q_a + s\,(q_b - q_a)$，所有关节同时到达。此时工具自身的轨迹是一条曲线，在桌面上方高处这无妨，而且这种运动完全不需要逆运动学。
#
# 两者都用**最小加加速度**（minimum-jerk）曲线 $s(\tau) = 10\tau^3 - 15\tau^4 + 6\tau^5$，$\tau = t/D$ 来安排时间：它在起点和终点都处于静止且加速度为零，所以伺服不会收到突变的指令，夹爪中的方块也不会被晃掉。它的峰值速度是平均速度的 15/8，由此根据速度上限确定每一段的时长：

# %%
tau = np.linspace(0.0, 1.0, 5)
print("s(τ) at τ = 0, 0.25, 0.5, 0.75, 1:", np.round(minimum_jerk(tau), 4))
print(f"peak speed / average speed = {PEAK_SPEED_FACTOR}")
for seg in plan.segments:
    print(f"  {seg.name:<13} {seg.kind:<6} {seg.t[0]:5.2f} .. {seg.t[-1]:5.2f} s")

# %% [markdown]
# 居中偏置在这些直线上起什么作用？第 9 章把偏置投影到任务的零空间 $N = I - J^+J$ 上，使它只移动关节而不移动工具。这里的任务是整个位姿，六个数，而 arm6 有六个关节：远离奇异位形时 $J$ 是可逆方阵，零空间为空。沿计划的每个路径点测量：

# %%
from armbook.studies.ch11_pick_and_place import nullspace_bias

b_max, nb_max = nullspace_bias(planner, plan)
print(f"largest |b| = {b_max:.3f} rad, largest |N b| = {nb_max:.1e} rad")

# %% [markdown]
# 偏置是存在的，但它的投影除舍入误差外为零：六个关节上的 6 维位姿任务没有留下可以用来让关节居中的多余运动。原章节的项目为这台机械臂加了同样的偏置（`IK_CENTER_BIAS = 0.05`）；实测表明它无从发挥作用。如果任务只是位置（三个多余关节），或者机械臂有第七个关节，它就会起作用。在这里让关节远离限位的，是分支和抓取偏航角的选择。

# %% [markdown]
# ## 画出路径
#
# 在任何东西运动之前，计划就可以被解读。沿时间排列的四幅图：关节角、工具速度、σ_min（第 7 章中到奇异位形的距离）以及限位裕度，即最接近限位的关节到限位的距离占其范围的比例（位于限位时为 0，居中时为 0.5）。

# %%
from armbook.demos.pick_place import path_plots

profile = path_profile(planner, plan)
print(f"peak tool speed {profile.tool_speed.max():.2f} m/s, smallest σ_min {profile.sigma_min.min():.3f}, "
      f"smallest limit margin {profile.limit_margin.min():.2f}")
path_plots(profile)

# %% [markdown]
# 工具在两段关节空间运动中最快，在直线上很慢，在那里它缓缓降到方块上和目标上。σ_min 始终远离零：没有穿过奇异位形，所以没有哪个 DLS 步长需要用精度去换取有界的步长。
#
# ## 在物理仿真上运行
#
# 现在计划变成指令。每个 2 ms 的物理步中，六个手臂伺服得到计划的 $q$，两个手指伺服得到计划的开口；其余由 `mj_step` 完成。位置伺服跟随运动中的指令会略有滞后，手指在方块挡住它们的地方停下，所以结果是测出来的，而不是假定的：方块最终在哪里、倾斜多少，以及被夹持期间它在夹爪中滑移多少（从 TCP 坐标系看到的方块中心，相对于手指刚闭合时它所在的位置）。
#
# 两项接触设置让抓取在这个时间步长下、在 CPU 上保持稳定：椭圆摩擦锥配合 `impratio` 10，防止方块在手指间蠕滑；以及指垫和方块上更硬的接触（`solref` 0.004 s，而不是 MuJoCo 默认的 0.02 s）。下面的深入探讨把它们与默认设置做了比较。

# %%
print("contact settings:", GRASP_SETTINGS)
result = sim.run(plan, arm.q)
print(result.message)
print(f"simulated {result.sim_seconds:.1f} s at {1000 * result.wall_seconds / result.sim_seconds:.1f} ms per simulated second")

# %% [markdown]
# 放置误差从何而来？在手指开始张开的那一刻，比较 TCP 与其计划位置，以及方块与 TCP：

# %%
t_closed, t_open = hold_interval(plan)
k_closed, k_open = np.searchsorted(result.t, [t_closed, t_open])
p_place_tcp = key_poses(task, plan.grasp_yaw, plan.place_yaw)["place"][:3, 3]
print(f"TCP from its planned place pose:     {1000 * np.linalg.norm(result.p_tcp[k_open] - p_place_tcp):.1f} mm")
print(f"block from its target, as it opens:  {1000 * np.linalg.norm(result.p_block[k_open] - task.place_centre):.1f} mm")
print(f"block moved in the gripper meanwhile: {1000 * result.max_slip:.1f} mm at most")

# %% [markdown]
# 伺服让 TCP 很接近其计划位置；误差大部分来自方块本身：手指闭合时它就稍稍偏离了 TCP，在被甩过去的途中又蠕滑了一点。5 mm 的滑移上限是本章划分“夹住”与“丢失”的界线。
#
# ## 交互面板
#
# 移动方块和目标。每次改动都会重新规划任务并在物理仿真上运行（约半秒）；时间滑块显示记录下的运行在任意时刻的状态，播放按钮逐帧演示，各图以光标同步跟随。机械臂无法完成的任务会在任何运动之前被拒绝，并给出原因。

# %%
from armbook.demos.pick_place import pick_place_panel

pick_place_panel(task)

# %% [markdown]
# ## 如实地失败
#
# 只在好的输入上才能工作的规划器还没有完成。下面是任务可能出错的三种方式，每种都会被发现，并用数值说明。
#
# **够不着。** 方块离基座 0.65 m：腕部中心离肩部的距离得超过上臂与前臂长度之和。

# %%
far = BlockTask(block_xy=(-0.65, 0.20), block_yaw=0.0, place_xy=(-0.10, -0.38))
print(planner.plan(far).message)

# %% [markdown]
# **在机械臂身后。** J1 转动范围为 ±170°，所以机械臂的正面无法朝向身后最后那 20°。在那里只有“back”分支能够到，向后仰过去，而它需要的 J2 超出了 J2 的范围：

# %%
behind = BlockTask(block_xy=(0.35, 0.01), block_yaw=0.0, place_xy=(-0.10, -0.38))
print(planner.plan(behind).message)

# %% [markdown]
# **打滑的抓取。** 计划没有问题，但手指很滑：指垫和方块的摩擦系数从 1.5 降到 0.05 后，机械臂抬起时手指的夹紧力再也托不住方块的重量。

# %%
slippery = Simulation.load()
for geom in GRASP_SETTINGS["geoms"]:
    slippery.model.geom(geom).friction[0] = 0.05
print(slippery.run(plan, arm.q).message)

# %% [markdown]
# ## 练习 11.1：抓取高度
#
# 方块放在桌上，夹爪从它正上方竖直下来。TCP 必须停在多高的世界坐标 $z$（m）处，指垫尖端才会停在桌面上方 5 mm？请从模型中读取指垫尺寸（`model.geom("finger_left_pad").size`：以 m 计的半尺寸，第一个沿工具方向），而不是看 XML 注释，并以米为单位给出 $z$。单元格里是一个典型的初次尝试；修改后再运行一次。
#
# <details><summary>提示</summary>
#
# TCP site 位于两个指垫之间、沿指垫长度的中点，所以尖端伸出 TCP 半个指垫长度。方块自身的高度不起作用：手指垂在方块两侧，所以尖端的高度从桌面量起。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# pad = model.geom("finger_left_pad")
# my_z = 0.005 + pad.size[0]      # 间隙 + 沿工具方向的半个指垫长度
# ```
#
# 得到 $z$ = 0.005 + 0.025 = 0.030 m，比方块中心（0.020 m）高 10 mm。这正是 `key_poses(task, ...)["grasp"]` 使用的高度：`GRASP_ABOVE_CENTRE` = 0.01 m（在中心上方）说的是同一件事。
#
# </details>

# %%
from armbook.exercises.ch11_pick_and_place import check_exercise_11_1

my_z = BLOCK_HALF  # grasp the block at its middle
print(check_exercise_11_1(my_z))

# %% [markdown]
# ## 练习 11.2：避开线槽的分支
#
# 工作区上方悬着一条线槽。它的底面比桌面高 0.33 m；考虑到肘部外壳 5 cm 的半径，肘部点（J3 轴线）和腕部中心都必须不高于线槽的**净空高度** 0.28 m（单元格会打印它）。机械臂必须到达方块 (-0.30, -0.20) m 上方的预抓取位姿。第 8 章的解析求解器列出了它的八个解；在线槽下面，机械臂可以采用哪一个？给出它在 `result.solutions` 中的下标。
#
# <details><summary>提示</summary>
#
# 每个解要做两项检验：`s.within_limits`，以及肘部的高度。对于高度，把这个解放进一个单独的 `ArmState`（`probe.update(s.q)`），读取 `probe.joint_anchors()` 中 J3 那一行（z 是最后一个元素）。为什么八个解的腕部中心高度都一样？
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# probe = ArmState(model)  # 第二个手臂状态：本章的 `arm` 留在 home 位置
# j3 = probe.names.index("j3")
#
# def elbow_height(s):
#     probe.update(s.q)
#     return probe.joint_anchors()[j3, 2]
#
# my_answer = next(k for k, s in enumerate(result.solutions)
#                  if s.within_limits and elbow_height(s) <= clearance)
# ```
#
# 得到解 2（front, elbow down, no flip）；它的孪生解 3（flip）同样正确。两个肩部朝向下的肘部朝上解（0、1、4、5）都把肘部放在 0.47 m，比净空高度高 0.19 m；back 且肘部朝下的解 6 和 7 让肘部保持在低处（0.09 m），但违反了 J2 的限位。腕部中心（0.225 m）对八个解都相同：仅由位姿就能确定它，它沿工具方向位于 TCP 上方 0.115 m 处。
#
# </details>

# %%
from armbook.exercises.ch11_pick_and_place import check_exercise_11_2, exercise_11_2_pose, exercise_11_2_tray

result = planner.ik.solve(exercise_11_2_pose())  # chapter 8's closed form, as above
print(result)
clearance = exercise_11_2_tray()["clearance"]
print(f"the tray's clearance: {clearance:.2f} m")

my_answer = next(k for k, s in enumerate(result.solutions) if s.within_limits)  # the first one the arm can take
print(check_exercise_11_2(my_answer))

# %% [markdown]
# ## 练习 11.3：抬高的平台
#
# 方块从模型给定的位置 (-0.35, 0) m 出发，必须放到一个 20 cm 高、顶面中心在 (0, -0.40) m 的平台上。为它写出 `BlockTask`，并说出放置构型必须使用哪种肘部（"up" 或 "down"）。在桌面上，这个放置点用两种肘部都能到达；放到平台上还行吗？用 `PickPlacePlanner` 规划一下，并查看搬运、预放置和放置位姿（`key_poses`）的解析解。
#
# <details><summary>提示</summary>
#
# `place_height` 是方块所站立的表面的高度：`BlockTask` 会自己加上半个方块（`task.place_centre`）。放置、其上方的预放置、搬运位姿和撤离由直线相连，所以规划器需要**一个**对它们全都适用的分支。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# my_task = BlockTask(e["block_xy"], e["block_yaw"], e["place_xy"], e["place_yaw"],
#                     place_height=e["platform_height"])          # 0.20 m，平台顶面
# my_elbow = "up"
# print(planner.plan(my_task).message)                            # 在 front, elbow up, no flip 分支上放置
# ```
#
# 在平台上，搬运和预放置位姿的肘部朝下解需要 J5 为 −140° 和 −137°，超出其 ±135° 的范围（back 肩部的解还违反 J2 限位）。单看放置位姿仍然允许肘部朝下（J5 = −128°），但竖直下降的直线无法在途中切换分支。在桌面上两种肘部都可行，规划器选肘部朝上，因为关节运动最少；平台让另一个选项不复存在。
#
# </details>

# %%
from armbook.exercises.ch11_pick_and_place import EXERCISE_11_3, check_exercise_11_3

e = EXERCISE_11_3
my_task = BlockTask(e["block_xy"], e["block_yaw"], e["place_xy"], e["place_yaw"],
                    place_height=e["platform_height"] + BLOCK_HALF)  # where the block's centre ends up
my_elbow = "down"  # a raised target: the elbow has to change
print(check_exercise_11_3(my_task, my_elbow))


# %% [markdown]
# ## 自我检测
#
# 1. 为什么规划器要在同一个手臂分支上求解预抓取、抓取和抬起？
# 2. 搬运是关节空间运动，接近是直线。为什么不反过来？
# 3. 对于夹持着方块、由伺服驱动的机械臂，为什么最小加加速度曲线是比匀速更好的时间安排？
# 4. 每个跟踪步都加了居中偏置，却什么也没改变。为什么？什么时候它才会起作用？
# 5. 计划是精确的，方块最终却偏了几毫米。误差从何而来？
# 6. 被拒绝的计划能告诉你哪些失败的运行告诉不了你的东西？
#
# <details><summary>答案</summary>
#
# 1. 它们由工具直线相连，关节连续地跟随直线；两个分支只在奇异位形处相交，所以一条直线不可能在途中切换分支。
# 2. 接近时手指不能摆动撞上方块，所以在那里工具的轨迹很重要；在桌面上方高处只有两端要紧，而关节空间运动不需要逆运动学，也不会在两个良好构型之间因为工具轨迹而意外碰上奇异位形。
# 3. 它以零速度、零加速度起步和停止：指令没有突变，伺服不会猛然一抖，夹持中的方块所受的惯性力也保持很小。
# 4. 任务是 6 个关节上的完整位姿（6 行）：远离奇异位形时 $J$ 可逆，$N = I - J^+J = 0$。如果任务只有位置，或者有第七个关节，$N$ 就会为偏置留下一些多余运动。
# 5. 来自伺服：位置伺服需要与指令有一点偏差才能施力，而且会滞后于运动中的指令；接触也是软的。计划本身在逆运动学容差范围内是精确的。
# 6. 在任何东西运动之前，就指出哪个关键位姿不可能实现以及原因（可达范围、关节限位、奇异位形）；失败的运行只能说明途中出了问题（滑移、碰撞）。
#
# </details>
#
# ## 小结
#
# * 一次抓取与放置就是在方块和目标上方叠放的七个关键位姿；自上而下的抓取让工具朝下，并把手指转到正对方块侧面（立方体有四个等价的偏航角）。
# * 每个关键位姿取一个闭式解：在限位之内，远离奇异位形，最接近机械臂当前所处的构型；由直线相连的位姿共用同一个分支。
# * 直线（位置沿直线、旋转用 slerp）由 DLS 逐个路径点跟踪；长距离搬运是关节空间运动。最小加加速度的时间安排让每一段都平缓地起步和停止。
# * 在六个关节上，完整位姿任务没有零空间：投影居中偏置测得为零。
# * 在物理仿真上，由伺服、接触和摩擦完成工作；运行由测得的数值来评判（放置误差、倾斜、夹爪内滑移、关节范围），每一种失败都用这些数值来说明。

# %% [markdown]
# ## 深入探讨：它有多可靠？
#
# *在桌面区域上规划并在物理仿真上运行许多带种子的任务；本书其余部分不依赖于这些内容。*
#
# 方块和目标在基座周围的一个圆环上均匀抽取，方向可以是机械臂正面能朝向的任何方向（J1 的范围减去 2° 的余量；再往外就是上面第二种失败所展示的机械臂身后的角落），偏航角随机：

# %%
from armbook.studies.ch11_pick_and_place import TABLE_RING, run_tasks, summarise, table_tasks, table_turn

runs = run_tasks(table_tasks(20, seed=0))
print(f"ring {TABLE_RING[0]}..{TABLE_RING[1]} m, up to {math.degrees(table_turn()):.0f} deg round from the front")
for key, value in summarise(runs).items():
    print(f"  {key:<34} {value:.1f}" if isinstance(value, float) else f"  {key:<34} {value}")
for run in runs:
    if not run.result.ok:
        print("  not placed:", run.result.message)

# %% [markdown]
# ## 深入探讨：为什么用这些接触设置？
#
# *同一个任务在 MuJoCo 默认接触设置及三种变体下的表现；后文不依赖于这些内容。*
#
# 抓取完全靠摩擦力维持，所以接触模型决定了机械臂甩动方块时，方块在手指间蠕滑多少。每种设置下夹爪内的最大滑移：

# %%
from armbook.studies.ch11_pick_and_place import contact_study

study = contact_study(task)
for name, run in study:
    print(f"  {name:<52} slip {run.max_slip * 1000:4.1f} mm, placed {run.placement_error * 1000:4.1f} mm off, "
          f"{'ok' if run.ok else 'FAILED'}")
print(f"MuJoCo's default solref slips {study[1][1].max_slip / study[0][1].max_slip:.1f} times as far as the chapter's settings")

# %% [markdown]
# 用 MuJoCo 默认的 `solref` 时接触很软：指垫陷进方块，机械臂加速时方块随之蠕滑，接近滑移上限。让方块保持原位的是更硬的接触；无论是 noslip 求解器还是减半的时间步长，单靠它们都做不到这一点；而在这个任务中，棱锥摩擦锥的滑移与椭圆摩擦锥差不多一样小。
