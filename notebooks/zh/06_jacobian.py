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
# [English](../06_jacobian.ipynb) · **中文**

# %% [markdown]
# # 6 · 雅可比矩阵
#
# **学习目标。** 学完本章，你将能够：
#
# 1. 把雅可比矩阵 $J = \partial x / \partial q$ 的一列理解为“这个关节产生的工具速度”，并说明 $\Delta x \approx J\,\Delta q$ 在多大范围内可信；
# 2. 用 `mj_jacSite` 从 MuJoCo 获取 $J$，并亲手写一个数值雅可比矩阵来检验它；
# 3. 读懂速度椭圆、Yoshikawa 可操作度指标，以及借助 $\tau = J^\mathsf{T} F$ 得到的力椭圆；
# 4. 区分世界坐标系下与工具坐标系下的雅可比矩阵，并按 dof 地址挑选列。
#
# 逆运动学要回答的问题是：哪种关节运动能把工具移到我想要的位置？正运动学无法直接回答，但它的*导数*可以，每次前进一小步。这个导数就是**雅可比矩阵**（Jacobian）。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import armbook  # noqa: F401  (chooses the GL backend before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.jacobian (this chapter's concept module)
from armbook.exercises.ch06_jacobian import (check_exercise_6_1, check_exercise_6_2, check_exercise_6_3,
                                             check_exercise_6_4, compare_numeric_jacobian)
from armbook.fk import KinematicChain
from armbook.jacobian import (body_jacobian, force_ellipsoid, linearisation_error, manipulability, numeric_jacobian,
                              numeric_pose_jacobian, site_jacobian, task_rows)
from armbook.joints import path_joints, scalar_joints, set_q
from armbook.models import load, site_id
from armbook.so3 import so3_log
from armbook.studies.ch06_jacobian import (MACHINE_EPS, dof_columns, fd_error_sweep, first_crossing,
                                           load_with_body_first, optimal_step)

np.set_printoptions(precision=4, suppress=True)

# %% [markdown]
# ## 从关节的微小运动到工具的微小运动
#
# 把工具位置写成关节的函数 $x = f(q)$。让关节稍微移动 $\Delta q$，由泰勒定理，工具的位移为
#
# $$\Delta x \;\approx\; J(q)\,\Delta q, \qquad J_{ik} = \frac{\partial x_i}{\partial q_k}.$$
#
# 对三连杆平面机械臂（`models/planar_3link.xml`，三个绕 $Y$ 轴的旋转关节，连杆长 0.3 m，site（标记点）为 `tip`），$J$ 是 3x3 矩阵。要按**列**来读它：第 $k$ 列是只有关节 $k$ 以 1 rad/s 转动时末端的速度（单位是每 rad/s 的 m/s，即 m/rad）。MuJoCo 用 `mj_jacSite` 精确地计算它；`site_jacobian` 先重新计算运动学，再保留机械臂的那几列（修改 `qpos` 后直接调用 `mj_jacSite`，会悄无声息地返回旧的雅可比矩阵：见[第 3 章](03_forward_kinematics.ipynb)）。在本章的 $q = (0.4, -0.6, 0.3)$ rad 处：

# %%
model, data = load("planar_3link")
joints = scalar_joints(model)
q_chapter = np.array([0.4, -0.6, 0.3])
set_q(model, data, joints, q_chapter)
J_pos, J_rot = site_jacobian(model, data, "tip", joints)
print("J_pos [m/rad] (rows x, y, z; columns j1, j2, j3):")
print(J_pos)
print("J_rot [rad/rad] (angular velocity of the tip frame per joint):")
print(J_rot)

# %% [markdown]
# 每一列的 $y$ 分量都是零：机械臂只在 $XZ$ 平面内运动。$J_\text{rot}$ 的每一列都是 $(0, 1, 0)$：每个旋转关节都以自身的速度让末端绕 $+Y$ 轴转动。
#
# 对旋转关节，位置列只需一行公式：关节 $k$ 让它之后的所有部分绕经过点 $o_k$ 的单位轴 $a_k$ 转动，所以位于 $p$ 的末端以 $a_k \times (p - o_k)$ 运动，方向垂直于力臂。MuJoCo 把各关节轴和锚点存放在 `data.xaxis`、`data.xanchor` 中：

# %%
tip = site_id(model, "tip")
p_tip = data.site_xpos[tip]
for k, joint in enumerate(joints):
    j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, joint.name)
    lever = p_tip - data.xanchor[j]
    column = np.cross(data.xaxis[j], lever)
    print(f"{joint.name}: lever arm {np.linalg.norm(lever):.4f} m, a x (p - o) = {column}, "
          f"differs from J_pos[:, {k}] by {np.abs(column - J_pos[:, k]).max():.1e}")

# %% [markdown]
# 第一个关节的力臂最长，所以它的列也最长。三列几乎都指向 $+x$：机械臂接近竖直，所以无论转动哪个关节，末端主要都是横向移动。请记住这一点，下面讲椭圆时会用到。
#
# 原章节用一次微小运动 $\Delta q = (0.01, -0.02, 0.005)$ rad 来检验这个预测：

# %%
dq = np.array([0.01, -0.02, 0.005])
p_before = data.site_xpos[tip].copy()
set_q(model, data, joints, q_chapter + dq)
mujoco.mj_kinematics(model, data)
dx_true = data.site_xpos[tip] - p_before
dx_pred = J_pos @ dq
print(f"true  Δx = {dx_true} m")
print(f"J·Δq     = {dx_pred} m")
set_q(model, data, joints, q_chapter)
print(f"difference {np.linalg.norm(dx_true - dx_pred):.2e} m, "
      f"{100 * np.linalg.norm(dx_true - dx_pred) / np.linalg.norm(dx_true):.2f} % of the motion")

# %% [markdown]
# 很接近，但并不相等：这个预测是一阶的，所以它*相对于*运动量的误差与 $\|\Delta q\|$ 成正比地增长。在许多方向上的测量表明（见最后一个深入探讨），在本书的两条机械臂上，关节步长达到 0.010 到 0.081 rad 时相对误差达到 1 %，步长再大约十倍时达到 10 %。这就是迭代式逆运动学每次只走一小步、并且每步都重新计算 $J$ 的原因。
#
# ## 数值解与解析解的对比
#
# 有限差分（finite difference）只需要正运动学。每次扰动一个关节，沿单位向量 $e_k$ 走一个小步长 $\varepsilon$：
#
# $$\text{forward: } J_{:,k} \approx \frac{f(q + \varepsilon e_k) - f(q)}{\varepsilon}, \qquad
# \text{central: } J_{:,k} \approx \frac{f(q + \varepsilon e_k) - f(q - \varepsilon e_k)}{2\varepsilon}.$$
#
# 由泰勒定理，前向差分的误差约为 $\frac{\varepsilon}{2}|f''|$，中心差分的误差约为 $\frac{\varepsilon^2}{6}|f'''|$（偶数阶项相互抵消）。旋转列需要用到对数映射，而且步长也不能太小：小结之后的两个深入探讨分别讨论这两点。
#
# ## 自己动手写：数值雅可比矩阵
#
# 下面是按你自己的写法实现的中心差分：`f` 是任意一个关节的函数（这里是末端位置，单位 m），`q` 是位形（rad），`eps` 是步长。检查程序会在每条机械臂的 60 个随机位形上，把它与库中的 `numeric_jacobian`（中心差分，相同步长）并排运行。然后把它改成前向差分 $(f(q + \varepsilon e_k) - f(q))/\varepsilon$，再运行一次该单元格：检查结果会显示两者最先在哪里出现差异，以及相差多少。

# %%
def my_jacobian(f, q, eps=1e-6):
    """Central differences: J[:, k] = (f(q + ε e_k) - f(q - ε e_k)) / (2ε), one column per joint."""
    f_q = np.asarray(f(q))
    J = np.zeros((f_q.size, q.size))
    for k in range(q.size):
        step = np.zeros(q.size)
        step[k] = eps  # ε e_k
        J[:, k] = (f(q + step) - f(q - step)) / (2 * eps)
    return J


print(compare_numeric_jacobian(my_jacobian))

# %% [markdown]
# 与 MuJoCo 的解析雅可比矩阵对比：你的中心差分和库中的前向差分，$\varepsilon = 10^{-6}$，作用于第 3 章的链式变换 FK（`KinematicChain`，与 MuJoCo 的雅可比矩阵代码相互独立），每条机械臂取 201 个位形；旋转列用 `numeric_pose_jacobian` 计算：

# %%
arms = {"planar_3link": ("tip", q_chapter), "arm6": ("end_effector", load("arm6")[0].key("ready").qpos[:6].copy())}
rng = np.random.default_rng(6)
for name, (site, q_show) in arms.items():
    m_, d_ = load(name)
    chain = KinematicChain.from_model(m_, site)
    tip_p = lambda q, chain=chain: chain.fk(q)[:3, 3]  # noqa: E731
    worst = []
    for q in [q_show, *chain.sample_q(200, rng) * 0.999]:  # 0.999: keep q ± ε inside the ranges
        set_q(m_, d_, list(chain.joints), q)
        Jp, Jr = site_jacobian(m_, d_, site, list(chain.joints))
        worst.append((np.abs(numeric_jacobian(tip_p, q, 1e-6, "forward") - Jp).max(),
                      np.abs(my_jacobian(tip_p, q) - Jp).max(),
                      np.abs(numeric_pose_jacobian(chain.fk, q, 1e-6, "central")[1] - Jr).max()))
    worst = np.array(worst)
    print(f"{name:>12}, largest |numeric - mj_jacSite| over 201 q: forward {worst[:, 0].max():.1e} m/rad, "
          f"your central {worst[:, 1].max():.1e} m/rad, rotation (log map) {worst[:, 2].max():.1e} rad/rad")

# %% [markdown]
# 原章节期望在前向步长为 $10^{-6}$ 时“约 1e-5”的一致性；实测的前向误差远低于此，而你的中心差分与 `mj_jacSite` 的差异在 $2 \times 10^{-10}$ m/rad 以内，又好了三个数量级。
#
# ## 练习 6.1：只用 MuJoCo 基本调用求数值雅可比矩阵
#
# 这是原章节的练习 3。只用 MuJoCo 的基本调用和前向差分，计算三连杆机械臂末端在 $q = (0.4, -0.6, 0.3)$ rad 处的数值雅可比矩阵，把 3x3 的结果（行为 $x, y, z$，列为 `j1, j2, j3`）传给 `check_exercise_6_1`：它会将结果与 `mj_jacSite` 比较，并指出可能的错误。下面的步长只是初步猜测：修改它，再运行一次该单元格。
#
# <details><summary>提示</summary>
#
# 前向差分的误差与步长成正比。这里的误差有多大？检查程序说它看起来像什么？
#
# </details>
#
# <details><summary>参考答案</summary>
#
# 取约 $10^{-6}$ 的步长：截断误差 $\frac{\varepsilon}{2}|f''|$ 从几 mm/rad 降到每弧度不到一微米，而舍入误差仍可忽略。
#
# ```python
# eps = 1e-6
# ```
#
# </details>

# %%
model3, data3 = load("planar_3link")
tip3 = mujoco.mj_name2id(model3, mujoco.mjtObj.mjOBJ_SITE, "tip")
q_ex = np.array([0.4, -0.6, 0.3])


def tip_position(q):
    data3.qpos[:] = q
    mujoco.mj_forward(model3, data3)
    return data3.site_xpos[tip3].copy()


eps = 1e-2  # <- the step: a first guess
J_mine = np.zeros((3, 3))
for k in range(3):
    step = np.zeros(3)
    step[k] = eps
    J_mine[:, k] = (tip_position(q_ex + step) - tip_position(q_ex)) / eps
print(check_exercise_6_1(J_mine))

# %% [markdown]
# 检查程序还能识别其他典型错误。下面是三个故意给错的答案：

# %%
J_good = numeric_jacobian(tip_position, q_ex, 1e-6)
print(check_exercise_6_1(J_good * np.pi / 180), "\n")   # differentiated per degree
print(check_exercise_6_1(-J_good), "\n")                # f(q) - f(q + ε) instead of the other way
data3.qpos[:] = 0.0
mujoco.mj_forward(model3, data3)
p0_stale = data3.site_xpos[tip3].copy()
J_stale = np.zeros((3, 3))
for k in range(3):
    data3.qpos[:] = q_ex + 1e-6 * np.eye(3)[k]        # qpos changed, but no mj_forward ...
    J_stale[:, k] = (data3.site_xpos[tip3] - p0_stale) / 1e-6   # ... so site_xpos is still the old one
print(check_exercise_6_1(J_stale))

# %% [markdown]
# ## 交互演示：末端处的各列
#
# 在末端，每个关节用一个箭头表示它在 $J_\text{pos}$ 中的那一列（颜色与该关节带动的连杆相同，每 m/rad 画 0.4 m）。右侧的图画出 $XZ$ 平面内的机械臂、同样的箭头，以及**速度椭圆**：所有满足 $\|\dot q\| = 1$ 的末端速度 $J\dot q$（下文详述）。这里画出的雅可比矩阵是*你的*：每次移动时，都在末端位置上运行 `my_jacobian`。把它改坏，重新运行这两个单元格，箭头就会反映出来。动手试试：把机械臂伸直（所有关节为 0），看椭圆退化成一条线段；折起肘部，看它变得饱满。在导出的 HTML 中，拖动条对 `j2`（`j3` 为 0，经过伸直位姿）和 `j3` 演示了这一过程。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.jacobian import planar_jacobian_demo

planar_demo = planar_jacobian_demo(q_chapter, numeric=my_jacobian)
planar_demo.offline("j2", np.linspace(-150, 60, 22), title="Sweep j2 with j3 = 0: the ellipse collapses at j2 = 0",
                    hold={"j3": 0.0})
planar_demo.offline("j3", np.linspace(-60, 180, 25), title="Sweep j3 at the chapter's j1, j2")
planar_demo

# %% [markdown]
# ## 练习 6.2：把一列读作末端速度
#
# 平面机械臂处于本章的 $q$（它的 `J_pos` 已在开头打印出来）。关节 `j1` 静止，`j2` 以 $+20$ °/s 转动，`j3` 以 $-45$ °/s 转动。末端速度 $(x, y, z)$ 是多少 m/s？把它存入 `v_tip` 并运行检查。下面的第一次尝试漏掉了一点：修改它，再运行一次该单元格。
#
# <details><summary>提示</summary>
#
# $\dot x = J\,\dot q$ 是各列之和，每列乘以对应关节的速度；而一列的单位是**每 rad/s** 的 m/s。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# 先把关节速度换算成 rad/s：$\dot x = 0.349\,J_{:,2} - 0.785\,J_{:,3}$。
#
# ```python
# v_tip = J_pos @ np.radians([0.0, 20.0, -45.0])
# ```
#
# </details>

# %%
v_tip = J_pos @ np.array([0.0, 20.0, -45.0])  # <- a first attempt
print(check_exercise_6_2(v_tip))

# %% [markdown]
# ## y 行在结构上恒为零
#
# $J$ 的奇异值 $\sigma_1 \ge \sigma_2 \ge \dots$ 衡量关节在最好、次好……方向上能产生多大的末端速度。平面机械臂完整的 3x3 `J_pos` 总有一个奇异值为零：

# %%
print(f"singular values of the 3x3 J_pos:      {manipulability(J_pos).sigma} m/rad")
J_xz = task_rows(J_pos, "xz")
print(f"singular values of its x, z rows (2x3): {manipulability(J_xz).sigma} m/rad")

# %% [markdown]
# 这个零**不是**奇异位形：在任何位形下，绕 $Y$ 轴的旋转关节都不会让末端沿 $Y$ 方向运动。奇异位形是机械臂失去了它通常具有的某个方向（这里是 $x$ 或 $z$），所以奇异性检测和椭圆都使用 2x3 的 `task_rows(J_pos, "xz")`。
#
# ## 可操作度椭圆与 Yoshikawa 指标
#
# 单位大小的关节速度 $\|\dot q\| \le 1$ 映射为末端速度的集合 $\{J\dot q\}$。借助奇异值分解 $J = U \Sigma V^\mathsf{T}$，这个集合是一个椭圆（三维中是椭球），其半轴为 $\sigma_i u_i$：$U$ 的列 $u_i$ 给出方向，奇异值给出长度。它也可以写成 $\{x : x^\mathsf{T} (J J^\mathsf{T})^{-1} x \le 1\}$。又长又窄的椭圆表示末端沿一个方向很容易运动，沿另一个方向却几乎动不了；退化的椭圆（一条线段）表示失去了一个方向：这就是奇异位形（singularity）。
#
# **Yoshikawa 可操作度指标**把这些浓缩为一个数 $w = \sqrt{\det(J J^\mathsf{T})} = \sigma_1 \sigma_2 \cdots$，它与椭圆的面积（椭球的体积）成正比，并且恰好在奇异位形处为零。对平面机械臂，取 $x, z$ 两行：

# %%
for label, q in [("chapter q", q_chapter), ("elbow bent", np.radians([20, -90, 60])),
                 ("stretched up", np.zeros(3)), ("nearly stretched", np.array([0.01, -0.01, 0.005]))]:
    set_q(model, data, joints, q)
    J2 = task_rows(site_jacobian(model, data, "tip", joints)[0], "xz")
    m = manipulability(J2)
    print(f"{label:>16}: σ = ({m.sigma[0]:.4f}, {m.sigma[1]:.5f}) m/rad, w = {m.w:.5f}, "
          f"√det(J Jᵀ) = {np.sqrt(max(np.linalg.det(J2 @ J2.T), 0.0)):.5f}, σ1/σ2 = {m.condition:.3g}")

# %% [markdown]
# 在本章的 $q$ 处椭圆很窄（各列几乎平行），弯曲的肘部给出更圆的椭圆，而伸直的机械臂在舍入误差范围内 $\sigma_2 = 0$：没有任何关节运动能让末端沿机械臂方向移动（第 7 章将详细剖析奇异位形）。
#
# ## 六轴机械臂的情形
#
# `models/arm6.xml` 的机械臂有六个旋转关节：它的 `J_pos` 是 3x6，$[J_\text{pos}; J_\text{rot}]$ 是 6x6。演示在 TCP（site `end_effector`）处画出*位置*椭球，并用箭头画出它的半轴 $\sigma_i u_i$（红色为最大），同时读出 $J_\text{pos}$（m/rad）和 6x6 矩阵的奇异值。拖动条分别扫动肘关节 `j3` 和腕关节 `j5`。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.jacobian import arm6_jacobian_demo

arm_demo = arm6_jacobian_demo()
arm_demo.offline("j3", np.linspace(-60, 190, 26), title="Sweep the elbow j3: the position ellipsoid flattens")
arm_demo.offline("j5", np.linspace(-130, 130, 27), title="Sweep the wrist pitch j5: the 6x6 loses rank at j5 = 0")
arm_demo

# %% [markdown]
# 在 `j3` 的扫动中，6x6 矩阵在肘部伸直时降秩；在 `j5` 的扫动中，它在 `j5 = 0` 处降秩，而位置椭球只是变扁；小结之后的一个深入探讨会测量降秩发生在哪里，并解释原因。
#
# ## 静力学：关节力矩 $\tau = J^\mathsf{T} F$ 与力椭圆
#
# 末端施加力 $F$（N）时，需要怎样的关节力矩来维持？对任意微小的 $\Delta q$，电机做的功 $\tau^\mathsf{T}\Delta q$ 等于末端做的功 $F^\mathsf{T} J\,\Delta q$，因此
#
# $$\tau = J^\mathsf{T} F \qquad (\text{N·m} = \text{m/rad} \times \text{N}),$$
#
# 即 `joint_torques(J, F)`（不计重力和摩擦）。满足 $\|\tau\| \le 1$ 的力矩所能维持的力是 $\{F : F^\mathsf{T} J J^\mathsf{T} F \le 1\}$：这是一个方向 $u_i$ *相同*、但半轴取**倒数** $u_i / \sigma_i$ 的椭圆（`force_ellipsoid`）。末端运动快的方向上推力弱；沿着在奇异位形处失去的方向，任何力都由结构而不是电机承担。下面给出各半轴，并检验轮廓上恰好有 $\|J^\mathsf{T} F\| = 1$：

# %%
from armbook.demos.jacobian import velocity_force_figure

for label, q in [("chapter q", q_chapter), ("elbow bent", np.radians([20, -90, 60]))]:
    set_q(model, data, joints, q)
    J2 = task_rows(site_jacobian(model, data, "tip", joints)[0], "xz")
    m, fe = manipulability(J2), force_ellipsoid(J2)
    outline = fe.axes @ np.vstack([np.cos(np.linspace(0, 2 * np.pi, 50)), np.sin(np.linspace(0, 2 * np.pi, 50))])
    print(f"{label:>10}: velocity semi-axes σ = ({m.sigma[0]:.4f}, {m.sigma[1]:.4f}) m/s per rad/s, "
          f"force semi-axes 1/σ = ({fe.radii[0]:.3f}, {fe.radii[1]:.3f}) N per N·m; "
          f"‖Jᵀ F‖ on the force outline: {np.linalg.norm(J2.T @ outline, axis=0).min():.6f} to "
          f"{np.linalg.norm(J2.T @ outline, axis=0).max():.6f}")
set_q(model, data, joints, q_chapter)
velocity_force_figure(J2, "planar arm with the elbow bent, q = (20°, -90°, 60°)")

# %% [markdown]
# ## 练习 6.3：末端力对应的关节力矩
#
# 在本章的 $q$ 处，末端要以 $F = (15, 0, -20)$ N（世界坐标系的 $x, y, z$）推压一个零件。`j1`、`j2`、`j3` 必须施加多大的力矩 $\tau$（N·m）？把结果存入 `tau`。下面的第一次尝试乘错了方向：修改它，再运行一次该单元格。
#
# <details><summary>提示</summary>
#
# $J$ 把关节运动映射为末端运动。力的传递方向正好相反，从末端传到关节：哪个矩阵能把末端力这个三维向量映射为每个关节一个力矩？
#
# </details>
#
# <details><summary>参考答案</summary>
#
# $\tau = J^\mathsf{T} F$：第 $k$ 个力矩是 $J$ 的第 $k$ 列（关节 $k$ 的力臂）与 $F$ 的点积。
#
# ```python
# tau = J_pos.T @ np.array([15.0, 0.0, -20.0])
# ```
#
# </details>

# %%
F = np.array([15.0, 0.0, -20.0])
tau = J_pos @ F  # <- a first attempt
print(check_exercise_6_3(tau))

# %% [markdown]
# ## 练习 6.4：最弱的方向
#
# 仍在本章的 $q$ 处：在 $\|\dot q\| \le 1$ 时，末端沿哪个单位方向 $(x, z)$ 运动得*最*慢？满足 $\|\tau\| \le 1$ N·m 的力矩沿该方向最多能维持多大的力（N）？把它们存入 `weak_dir` 和 `F_max`。下面的第一次尝试选了最短一列的方向和沿该方向的速度：把两者都改掉，再运行一次。
#
# <details><summary>提示</summary>
#
# 速度椭圆的短轴是 $x, z$ 两行做 SVD 得到的 $u_2$；力椭圆的轴与它相同，长度取倒数。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# U, sigma, _ = np.linalg.svd(J_xz)
# weak_dir, F_max = U[:, 1], 1 / sigma[1]
# ```
#
# </details>

# %%
shortest = J_xz[:, 2]  # j3's column, the shortest
weak_dir = shortest / np.linalg.norm(shortest)  # <- a first attempt
F_max = manipulability(J_xz).sigma[1]           # <- a first attempt
print(check_exercise_6_4(weak_dir, F_max))

# %% [markdown]
# ## 世界坐标系还是工具坐标系：同一个雅可比矩阵的两种写法
#
# `mj_jacSite` 用**世界**坐标写出两部分：第 $k$ 列是 site 沿世界坐标系 $x, y, z$ 轴的速度 $v$ 和角速度 $\omega$。工具自身的坐标轴往往更有用（工具沿其接近轴，也就是 arm6 自身的 $-x$ 轴，前进得多快？）。在 site 坐标系中，这两个向量是 $R^\mathsf{T} v$ 和 $R^\mathsf{T}\omega$，其中 $R = R_\text{world,site}$：
#
# $$J_\text{body} = \begin{bmatrix} R^\mathsf{T} & 0 \\ 0 & R^\mathsf{T}\end{bmatrix} J_\text{world}$$
#
# （`body_jacobian`：只有坐标轴变了，参考点仍是 site；Lynch 和 Park 的*空间雅可比矩阵*（space Jacobian）还会把参考点移到世界原点，所以是另一个矩阵。）检验方法是在 site 坐标系中做有限差分：从 $q$ 处的坐标系看到的位移 $R^\mathsf{T}(p(q + \varepsilon e_k) - p(q - \varepsilon e_k))/2\varepsilon$，以及从*右侧*相乘的旋转 $\log(R(q)^\mathsf{T} R(q \pm \varepsilon e_k))$：

# %%
model6, data6 = load("arm6")
arm = path_joints(model6, "end_effector")  # j1..j6, the chain to the tool
home_deg = np.degrees(model6.key("ready").qpos[:6])  # the "ready" keyframe of arm6.xml
chain6 = KinematicChain.from_model(model6, "end_effector")
q6 = np.radians(home_deg)
set_q(model6, data6, arm, q6)
Jp6, Jr6 = site_jacobian(model6, data6, "end_effector", arm)
T0 = chain6.fk(q6)
Jp_body, Jr_body = body_jacobian(Jp6, Jr6, T0[:3, :3])
R0 = T0[:3, :3]
Np_body = numeric_jacobian(lambda q: R0.T @ chain6.fk(q)[:3, 3], q6, 1e-6, "central")          # seen from the frame at q6
Nr_body = numeric_jacobian(lambda q: so3_log(R0.T @ chain6.fk(q)[:3, :3]), q6, 1e-6, "central")  # rotation from the right
print("J_pos in the tool frame [m/rad] (rows: tool x, y, z):")
print(Jp_body)
print(f"largest difference from the site-frame finite difference: position {np.abs(Jp_body - Np_body).max():.1e} m/rad, "
      f"rotation {np.abs(Jr_body - Nr_body).max():.1e} rad/rad")
print(f"world and tool J_pos differ by up to {np.abs(Jp6 - Jp_body).max():.3f} m/rad; "
      f"singular values equal: {np.allclose(manipulability(Jp6).sigma, manipulability(Jp_body).sigma)}")

# %% [markdown]
# 第 1 行是沿工具自身 $x$ 轴的速度，所以 $-J_\text{body}[0, k]$ 就是关节 $k$ 让工具沿接近方向前进的速度。各元素变了，奇异值不变。
#
# ## 陷阱：切片 `jacp[:, :6]`
#
# `mj_jacSite` 填充一个 $3 \times n_v$ 矩阵，**整个模型**的每个 dof 各占一列：对 `arm6.xml`，$n_v = 14$（六个旋转关节、两个手指移动关节、自由方块的六个 dof）。原章节把 `jacp[:, :6]` 当作机械臂的雅可比矩阵，这只是因为机械臂在 XML 中排在最前面才行得通（MuJoCo 按 body 的顺序给 dof 编号）。`load_with_body_first` 把方块的 `<body>` 移到机械臂之前（所有位姿保持不变）：

# %%
model_a, data_a = load("arm6")
model_b, data_b = load_with_body_first("arm6", "block")
for label, m_ in (("arm6.xml", model_a), ("block first", model_b)):
    rows = dof_columns(m_)
    print(f"{label:>12}: nv = {m_.nv}; dofs 0-5 belong to {sorted({r[1] for r in rows[:6]})}, "
          f"j1 is dof {next(r[0] for r in rows if r[1] == 'j1')}")
arm_names = [j.name for j in arm]
q_arm = np.radians(home_deg)
for label, m_, d_ in (("arm6.xml", model_a, data_a), ("block first", model_b, data_b)):
    set_q(m_, d_, scalar_joints(m_, arm_names), q_arm)
    mujoco.mj_forward(m_, d_)
    jacp = np.zeros((3, m_.nv))
    mujoco.mj_jacSite(m_, d_, jacp, None, mujoco.mj_name2id(m_, mujoco.mjtObj.mjOBJ_SITE, "end_effector"))
    by_address, _ = site_jacobian(m_, d_, "end_effector", arm_names)
    print(f"{label:>12}: |jacp[:, :6] - J by dof address| = {np.abs(jacp[:, :6] - by_address).max():.3f}, "
          f"largest entry of jacp[:, :6] = {np.abs(jacp[:, :6]).max():.3f}")

# %% [markdown]
# 在重排后的模型中，`jacp[:, :6]` 是方块的那几列，全部为零：基于它的 IK 步不会让机械臂运动，也没有任何迹象提示出了错。应按每个关节的 **dof 地址** `model.jnt_dofadr[joint_id]` 选择列，就像 `site_jacobian` 那样（`qpos` 则按 `jnt_qposadr` 选择：自由关节有 7 个位置数，却只有 6 个 dof）。
#
# ## 自我检测
#
# 1. 用文字说明：机械臂雅可比矩阵的第 2 列是什么？单位是什么？
# 2. 为什么平面机械臂的 3x3 `J_pos` 总有一个零奇异值？为什么这不必担心？
# 3. 步长 $\varepsilon = 10^{-4}$ 的前向差分误差为 $E$。$\varepsilon = 10^{-5}$ 时误差大约是多少？中心差分在 $10^{-4}$ 时呢？
# 4. 速度椭圆沿 $x$ 方向长、沿 $z$ 方向短。机械臂沿哪个方向推力最大？
# 5. 世界坐标系下与工具坐标系下的雅可比矩阵有相同的奇异值吗？元素相同吗？
# 6. 模型中传送带的移动关节排在机械臂之前。`jacp[:, :6]` 会出什么问题？
#
# <details><summary>答案</summary>
#
# 1. 只有关节 2 以单位速度运动（其他关节都静止）时工具的速度：单位是每 rad/s 的 m/s，对旋转关节即 m/rad（对移动关节为 m/m）。旋转部分的单位是 rad/rad。
# 2. 机械臂只在 $XZ$ 平面内运动，所以 $y$ 行恒为零；一个在*所有*位形下都存在的零奇异值是坐标的性质，而不是失去了某个方向。奇异性检测和椭圆应使用 $x, z$ 两行（`task_rows`）。
# 3. 截断误差与 $\varepsilon$ 成正比：约为 $E/10$（此时舍入误差仍可忽略）。中心差分是二阶的，误差 $\sim\varepsilon^2$：在 $10^{-4}$ 时它比 $E$ 低好几个数量级。
# 4. 沿 $z$ 方向：力椭圆的轴与速度椭圆相同，长度为倒数 $1/\sigma_i$，所以速度椭圆的短轴就是力椭圆的长轴。由 $\tau = J^\mathsf{T}F$ 可知，沿着关节几乎无法让末端运动的方向施力，只需要很小的力矩。
# 5. 奇异值相同（两者只差一个旋转，而旋转保持长度），但元素不同：一个的行是世界坐标系的轴，另一个的行是工具的轴。
# 6. 移动关节的 dof 排在最前面，所以 `jacp[:, :6]` 包含的是传送带的一列和机械臂六列中的五列。应按每个关节的 dof 地址（`model.jnt_dofadr`）挑选列，就像 `site_jacobian` 那样。
#
# </details>
#
# ## 小结
#
# * $J = \partial x / \partial q$，$\Delta x \approx J\,\Delta q$；第 $k$ 列是只有关节 $k$ 运动时工具的速度，对旋转关节为 $a_k \times (p - o_k)$。这一近似的相对误差随 $\|\Delta q\|$ 增大。
# * `mj_jacSite` 精确地给出它，以世界坐标表示，覆盖**全部** $n_v$ 个 dof：应在运动学更新之后，按 dof 地址挑出机械臂的列。
# * 用有限差分检验它：前向差分误差 $\sim\varepsilon$，中心差分 $\sim\varepsilon^2$。
# * 奇异值给出速度椭圆（$\sigma_i u_i$）和 $w = \sqrt{\det(JJ^\mathsf{T})}$，后者在奇异位形处为零（平面机械臂取平面内的两行）。转置给出静力学关系 $\tau = J^\mathsf{T}F$ 和力椭圆（$u_i/\sigma_i$）。
# * $J_\text{body} = \operatorname{diag}(R^\mathsf{T}, R^\mathsf{T})\,J_\text{world}$：同样的速度，沿工具的坐标轴表示。

# %% [markdown]
# ## 深入探讨：通过对数映射求旋转列
#
# *本节用途：有限差分如何处理姿态，以及为什么它对串联链是精确的；本书其余部分不依赖于本节。*
#
# 姿态用旋转矩阵表示，而 $R(q+\varepsilon e_k) - R(q)$ 既不是旋转，也不是角速度。`mj_jacSite` 在 `jacr` 中返回的量是世界坐标系下的角速度 $\omega$，而把 $R(q)$ 转到 $R(q+\varepsilon e_k)$ 的旋转是 $\Delta R = R(q+\varepsilon e_k)\,R(q)^\mathsf{T}$（在世界坐标系中，所以从左侧相乘）。它的**对数映射**给出旋转向量 $\varphi = \theta\,a$（角度乘以轴；`so3_log`），而 $\varphi / \varepsilon$ 就是这一步内的平均角速度：
#
# $$J_{\text{rot}\,:,k} \approx \frac{\log\!\big(R(q+\varepsilon e_k)\,R(q)^\mathsf{T}\big)^\vee}{\varepsilon}.$$
#
# `numeric_pose_jacobian` 就是这样做的。上面它的旋转误差极小，这并非侥幸：只移动关节 $k$ 时，它之后的一切都绕一根固定的世界轴转动，$R(q + \varepsilon e_k) = \text{Rot}(a_k^\text{world}, \varepsilon)\,R(q)$ 严格成立，所以对数恰好是 $\varepsilon\, a_k^\text{world}$，只剩下舍入误差。若走捷径，只取 $\Delta R$ 的反对称部分 $\tfrac12(\Delta R - \Delta R^\mathsf{T})^\vee = \sin\varepsilon\; a$，相对误差为 $1 - \sin\varepsilon/\varepsilon \approx \varepsilon^2/6$。在六轴机械臂上用大步长试一试：

# %%
R0 = chain6.fk(q6)[:3, :3]
for eps in (1e-1, 1e-2):
    log_cols, skew_cols = [], []
    for k in range(6):
        dR = chain6.fk(q6 + eps * np.eye(6)[k])[:3, :3] @ R0.T
        log_cols.append(so3_log(dR) / eps)
        skew_cols.append(0.5 * np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]]) / eps)
    print(f"ε = {eps:g}: log map error {np.abs(np.array(log_cols).T - Jr6).max():.1e}, "
          f"skew-part-only error {np.abs(np.array(skew_cols).T - Jr6).max():.1e}  (ε²/6 = {eps**2 / 6:.1e})")

# %% [markdown]
# ## 深入探讨：如何选择有限差分的步长
#
# *本节用途：通过测量说明为什么取 $\varepsilon = 10^{-6}$ 而不是 $10^{-12}$；本书其余部分不依赖于本节。*
#
# 更小的步长会减小截断误差，但 $f(q+\varepsilon e_k)$ 与 $f(q)$ 这两个值开头相同的位数越来越多，它们的差只保留剩下的位数。每个值都被舍入到约 $u|f|$ 的精度（$u$ 为机器精度），所以差值带有量级为 $u|f|/\varepsilon$ 的舍入误差，它随 $\varepsilon$ 减小反而*增大*。前向差分的总误差大致为
#
# $$E(\varepsilon) \approx \tfrac{1}{2}|f''|\,\varepsilon + \frac{2u|f|}{\varepsilon}
# \quad\Rightarrow\quad \varepsilon^* \approx \sqrt{u} \text{ for } |f| \sim |f''| \sim 1,$$
#
# 中心差分的总误差则为 $\tfrac{1}{6}|f'''|\,\varepsilon^2 + u|f|/\varepsilon$，在 $\varepsilon^* \approx \sqrt[3]{u}$ 附近最小。对 float64：

# %%
print(f"machine epsilon u = {MACHINE_EPS:.3e}")
print(f"forward: optimal step ~ sqrt(u) = {optimal_step('forward'):.2e}, "
      f"central: optimal step ~ cbrt(u) = {optimal_step('central'):.2e}")

# %% [markdown]
# 测量内容：平面机械臂在本章 $q$ 处 $J_\text{pos}$ 的最大误差，步长从 $10^{-1}$ 到 $10^{-12}$ 共 45 个，分别用前向差分和中心差分，另外加上旋转部分的前向差分（对数映射）作为对照。

# %%
from armbook.demos.jacobian import fd_error_figure

chain3 = KinematicChain.from_model(model, "tip")
set_q(model, data, joints, q_chapter)
J_pos, J_rot = site_jacobian(model, data, "tip", joints)
eps_values = np.logspace(-1, -12, 45)
tip_of = lambda q: chain3.fk(q)[:3, 3]  # noqa: E731
errors = {method: fd_error_sweep(tip_of, q_chapter, J_pos, eps_values, method) for method in ("forward", "central")}
errors["rotation, forward (log map)"] = np.array(
    [np.abs(numeric_pose_jacobian(chain3.fk, q_chapter, e, "forward")[1] - J_rot).max() for e in eps_values])
for method in ("forward", "central"):
    i = int(np.argmin(errors[method]))
    print(f"{method:>7}: smallest error {errors[method][i]:.1e} m/rad at ε = {eps_values[i]:.1e}; "
          f"at ε = 1e-6: {errors[method][np.argmin(abs(eps_values - 1e-6))]:.1e}")
for lo, hi in ((1e-1, 1e-3), (1e-10, 1e-12)):
    sel = (eps_values <= lo) & (eps_values >= hi)
    slopes = [np.polyfit(np.log(eps_values[sel]), np.log(errors[m][sel]), 1)[0] for m in ("forward", "central")]
    print(f"fitted log-log slope for ε in [{hi:.0e}, {lo:.0e}]: forward {slopes[0]:.2f}, central {slopes[1]:.2f}")
fd_error_figure(eps_values, {f"{k} (position)" if k in ("forward", "central") else k: v for k, v in errors.items()})

# %% [markdown]
# 从左（大步长）往右（小步长）读这张图。左侧的误差沿截断误差的斜率下降，前向为 1，中心为 2，拟合结果也证实了这一点；右侧的误差沿舍入误差的斜率 $-1$ 回升，并且变得杂乱。最小值位于预测的 $\sqrt u$ 和 $\sqrt[3]u$ 附近。正如第一个深入探讨所解释的，旋转曲线根本没有截断误差分支：它只显示舍入误差。
#
# **为什么 $\varepsilon = 10^{-6}$ 是合理的前向步长。** 它不是最优值，大约比最优值大一百倍，它的误差来自截断，这里约为每弧度零点几微米。但它位于误差谷底平缓的一侧。最优值 $\sqrt u$ 假定 $f$ 以满精度计算，且 $|f|$ 和 $|f''|$ 的量级为 1；如果 FK 损失了几位有效数字（链很长、某处用了 float32、仿真器的容差），舍入误差分支就会上移，最优值随之左移，这时恰好取在原最优值处的步长就会落在陡峭的舍入误差一侧。在 $10^{-6}$ 处，舍入误差项仍远小于截断误差项，所以结果是可预测的，而且对任何 IK 步都足够精确。

# %% [markdown]
# ## 深入探讨：$\Delta x \approx J\,\Delta q$ 能用到多远？
#
# *本节用途：“关节走几百分之一弧度后误差达到 1 %”这一说法背后的测量；本书其余部分不依赖于本节。*
#
# 线性预测只在极限情况下才是精确的。在关节空间中取一个固定的随机方向，沿它走 $\|\Delta q\|$（从 $10^{-4}$ 到 1 rad），把 $J\Delta q$ 与真实的 FK 位移比较，两条机械臂都做一遍（另外对 30 个方向也做同样的比较）：

# %%
from armbook.demos.jacobian import linearisation_figure

norms = np.logspace(-4, 0, 41)
directions = np.random.default_rng(6)
lin_errors = {}
for name, (site, q0) in arms.items():
    m_, d_ = load(name)
    chain = KinematicChain.from_model(m_, site)
    set_q(m_, d_, list(chain.joints), q0)
    Jp, _ = site_jacobian(m_, d_, site, list(chain.joints))
    fk_p = lambda q, chain=chain: chain.fk(q)[:3, 3]  # noqa: E731  (raises if a step leaves the joint ranges)
    lin_errors[name] = err = linearisation_error(fk_p, Jp, q0, directions.normal(size=chain.n), norms)
    slope = np.polyfit(np.log(norms[:21]), np.log(err[:21]), 1)[0]
    t1, t10 = first_crossing(norms, err, 0.01), first_crossing(norms, err, 0.10)
    print(f"{name:>12}: relative error {err[0]:.1e} at |Δq| = 1e-4, {err[-1]:.2f} at 1 rad; slope {slope:.2f}; "
          f"1 % reached at |Δq| = {t1:.3f} rad ({np.degrees(t1):.1f}°), 10 % at {t10:.3f} rad ({np.degrees(t10):.1f}°)")
    others = []
    for _ in range(30):
        e = linearisation_error(fk_p, Jp, q0, directions.normal(size=chain.n), norms)
        others.append([first_crossing(norms, e, 0.01), first_crossing(norms, e, 0.10)])
    lo, hi = np.nanmin(np.array(others), axis=0), np.nanmax(np.array(others), axis=0)
    print(f"{'':>12}  30 other random directions: 1 % at {lo[0]:.3f} to {hi[0]:.3f} rad "
          f"({np.degrees(lo[0]):.2f}° to {np.degrees(hi[0]):.2f}°), 10 % at {lo[1]:.3f} to {hi[1]:.3f} rad "
          f"({np.isnan(np.array(others)[:, 1]).sum()} never reach 10 % within 1 rad)")
linearisation_figure(norms, lin_errors)

# %% [markdown]
# 相对误差与 $\|\Delta q\|$ 成正比地增长（斜率 1），因为被忽略的第一项是二次的：$\Delta x = J\Delta q + O(\|\Delta q\|^2)$，所以*相对于*运动量的误差是 $O(\|\Delta q\|)$。近似在哪里失效取决于方向：在另外 30 个方向上，平面机械臂在关节步长为 0.010 到 0.035 rad（0.55° 到 2.00°）时达到 1 %，六轴机械臂在 0.016 到 0.081 rad（0.94° 到 4.65°）时达到 1 %；由于斜率为 1，步长再大约十倍时达到 10 %。超出这个范围，$J\Delta q$ 充其量只是一个粗略的方向。这就是迭代式逆运动学要走许多小步，或者用系数 $\alpha < 1$ 缩放每一步，并且每次都重新计算 $J$ 的原因。

# %% [markdown]
# ## 深入探讨：六轴机械臂在哪里失去一个方向
#
# *本节用途：把演示中的两次扫动变成数字，并说明为什么位置椭球看不出 6x6 矩阵所显示的现象；第 7 章会全面讲解奇异位形，并且不依赖于本节。*
#
# 扫动从演示的位姿开始。腕部中心位于沿前臂 0.28 m、偏离肘关节轴 0.03 m 处，所以肘部在 $q_3 = \operatorname{atan2}(0.28, 0.03)$ 时“伸直”。在 `j3` 的 1° 网格上：仅含 `j1`-`j3` 的 `J_pos`、`J_pos`（3x6）以及 6x6 矩阵，它们的最小奇异值分别在哪里最低？

# %%
wrist_x, _, wrist_z = model6.body("link4").pos
print(f"stretched elbow at q3 = atan2({-wrist_x:.2f}, {wrist_z:.2f}) = {np.degrees(np.arctan2(-wrist_x, wrist_z)):.1f}°")


def smallest_sigmas(q_deg):
    """Smallest σ of J_pos[:, j1..j3], of J_pos and of [J_pos; J_rot] at q (degrees)."""
    set_q(model6, data6, arm, np.radians(q_deg))
    Jp, Jr = site_jacobian(model6, data6, "end_effector", arm)
    return [manipulability(J).sigma[-1] for J in (Jp[:, :3], Jp, np.vstack([Jp, Jr]))]


def scan(index, values):
    table = []
    for v in values:
        q_deg = home_deg.copy()
        q_deg[index] = v
        table.append(smallest_sigmas(q_deg))
    return np.array(table)


j3_grid = np.arange(-60.0, 191.0)
table = scan(2, j3_grid)
lowest_at = {}
for col, label in enumerate(("J_pos of j1-j3 (3x3)", "J_pos (3x6)", "[J_pos; J_rot] (6x6)")):
    i = int(np.argmin(table[:, col]))
    lowest_at[col] = j3_grid[i]
    print(f"j3 sweep, {label:>21}: lowest smallest-σ {table[i, col]:.4f} at j3 = {j3_grid[i]:.0f}°, "
          f"at the start pose (j3 = 40°) {table[100, col]:.4f}")
print(f"the arm part and the 6x6 reach their lowest {abs(lowest_at[0] - lowest_at[2]):.0f}° apart")
for v, row in zip([-10, 0, 10], scan(4, [-10, 0, 10])):
    print(f"j5 = {v:>3}°: smallest σ of J_pos {row[1]:.4f} m/rad, of [J_pos; J_rot] {row[2]:.4f}")

# %% [markdown]
# 在肘部伸直处，**6x6** 矩阵是奇异的（在打印精度内）：这是肘部奇异位形，此时腕部中心不能再沿着指向肩部的直线运动。仅含 `j1`-`j3` 的 `J_pos` 也几乎失去一个方向，但要再多转 15°（99° 对 84°），因为它移动的是比腕部中心远 0.115 m 的 TCP，而不是腕部中心。完整的 3x6 `J_pos` 则远离零：腕部关节仍能让 TCP 沿失去的方向摆动。在 `j5 = 0` 处 6x6 矩阵再次奇异，而 `J_pos` 毫无察觉：`j4` 和 `j6` 的轴共线，失去了一个姿态方向。（6x6 矩阵混合了 m/rad 与 rad/rad，所以只有它的零点与长度单位无关，奇异值的大小则不然。）
