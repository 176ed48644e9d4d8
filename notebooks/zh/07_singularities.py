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
# [English](../07_singularities.ipynb) · **中文**

# %% [markdown]
# # 7 · 奇异位形：伪逆与阻尼最小二乘
#
# **学习目标。** 学完本章，你将能够：
#
# 1. 从几何图像和“某个奇异值为零”两个角度说明什么是奇异位形（singular configuration）；
# 2. 把雅可比矩阵的 SVD 理解为“每个方向都乘以 1/σ”，并预判伪逆何时会发散；
# 3. 为平面机械臂选对“最小奇异值”；
# 4. 亲手写出阻尼最小二乘（damped least squares，DLS）步，给出其最大步长的上界，并选择 λ：取固定值，或随 σ_min 自适应；
# 5. 解释为什么*接近*奇异比*恰好*奇异更危险；
# 6. 识别六轴机械臂的边界奇异、腕部奇异和肩部奇异。
#
# 把手臂伸向一个刚好够不着的东西：无论怎样弯曲肘部，都再也伸不远了，手的一个运动方向消失了。对机器人来说，这样的位姿就是**奇异位形**（singularity）。在它附近，工具仍能朝那个方向运动，但所需的关节运动会无限增大；逆运动学的一步如果硬要这样走，关节就会疯狂旋转。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import math

import armbook  # noqa: F401  (first: it picks MuJoCo's OpenGL backend before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.singularity (this chapter's concept module)
from armbook.jacobian import motion_plane, site_jacobian
from armbook.joints import path_joints, scalar_joints, set_q
from armbook.models import load
from armbook.singularity import (adaptive_damping, adaptive_dls_step, dls_gain_max, dls_step, lost_direction, pinv_step,
                                 sigma_min, singular_values, switched_step)
from armbook.studies.ch07_singularities import (ADAPTIVE_THRESHOLD, SWEEP_DX, SWEEP_EPS, SWEEP_LAMBDA,
                                                format_strategy_table, format_sweep_table, near_straight_q,
                                                planar_jacobian, planar_sweep, strategy_sweep)

model, data = load("planar_3link")
joints = scalar_joints(model)

# %% [markdown]
# ## 丢失的方向
#
# 三连杆平面机械臂（`models/planar_3link.xml`）有三根 0.3 m 的连杆和三个绕 $Y$ 轴的旋转关节：其末端在 $XZ$ 平面内运动。让它竖直站立，即 $q = 0$，再看位置雅可比矩阵 $J_{pos} = \partial p / \partial q$（m/rad）：

# %%
set_q(model, data, joints, [0.0, 0.0, 0.0])
J_pos, _ = site_jacobian(model, data, "tip", joints)
print("J_pos at q = 0 (rows x, y, z; m/rad):")
print(np.round(J_pos, 4))

# %% [markdown]
# 每个关节都只能让末端沿 $X$ 向侧面摆动，没有一个能把它沿 $Z$ 再往上推。$z$ 行*在这个位姿下*为零（而 $y$ 行在任何位姿下都为零：所有关节都绕 $Y$ 轴转动）。把机械臂稍稍弯曲，取 $q = (\varepsilon, -\varepsilon, \varepsilon/2)$，$\varepsilon = 0.01$ rad：$z$ 行又出现了，但非常小，于是沿 $Z$ 移动 1 cm 需要很大的关节步长：

# %%
eps = 0.01
set_q(model, data, joints, near_straight_q(eps))
J_pos, _ = site_jacobian(model, data, "tip", joints)
dx = np.array(SWEEP_DX)
dq = pinv_step(J_pos, dx)
print("J_pos at eps = 0.01 rad:")
print(np.round(J_pos, 5))
print(f"pinv step for dx = {dx} m: dq = {np.round(dq, 3)} rad, |dq| = {np.linalg.norm(dq):.3f} rad")
print(f"J_pos @ dq = {np.round(J_pos @ dq, 6) + 0.0} m  (the linear model is satisfied exactly)")

# %% [markdown]
# ## SVD 视角：每个方向都乘以 1/σ
#
# 奇异值分解把任意雅可比矩阵写成若干秩一矩阵之和：
#
# $$J = U \Sigma V^\mathsf{T} = \sum_i \sigma_i\, u_i v_i^\mathsf{T}, \qquad \sigma_1 \ge \sigma_2 \ge \dots \ge 0 .$$
#
# 沿单位向量 $v_i$ 的关节运动使工具沿 $u_i$ 运动，速率为 $\sigma_i$（m/rad）。伪逆（pseudo-inverse）则反过来求解：
#
# $$\Delta q = J^{+} \Delta x = \sum_i \frac{u_i \cdot \Delta x}{\sigma_i}\, v_i ,$$
#
# 因此期望步长的每个分量都要**除以对应的 σ**。在 ε = 0.01 时，于 $XZ$ 平面内：

# %%
J, plane = planar_jacobian(model, data, near_straight_q(eps))
dx_xz = dx[[0, 2]]
U, s, Vt = np.linalg.svd(J)
print(f"motion plane: {plane}; J has shape {J.shape}")
for i in range(len(s)):
    c = U[:, i] @ dx_xz
    print(f"sigma_{i + 1} = {s[i]:.5f} m/rad  u_{i + 1} (x, z) = {np.round(U[:, i], 4)}  "
          f"u.dx = {c:+.6f} m  -> {c / s[i]:+.3f} rad along v_{i + 1} = {np.round(Vt[i], 3)}")
dq_svd = sum((U[:, i] @ dx_xz) / s[i] * Vt[i] for i in range(len(s)))
print(f"sum over directions: |dq| = {np.linalg.norm(dq_svd):.3f} rad; np.linalg.pinv gives {np.linalg.norm(pinv_step(J, dx_xz)):.3f} rad")

# %% [markdown]
# 弱方向 $u_2$ 几乎正好是 $Z$ 方向，即沿机械臂向外；1 cm 的位移几乎全部落在这个方向上，却要除以一个约为 1 mm/rad 的 σ。
#
# ## 哪个奇异值才是“σ_min”？
#
# MuJoCo 给出的是 3x3 的位置雅可比矩阵。它的第三个奇异值**在任何位姿下都为零**，这并不是因为机械臂处于奇异位形，而是因为它的 $y$ 行在结构上恒为零：

# %%
for q in ([0.3, 0.4, -0.5], near_straight_q(0.01)):
    set_q(model, data, joints, q)
    J_pos, _ = site_jacobian(model, data, "tip", joints)
    print(f"q = {np.round(q, 3)}: singular values of the 3x3 J_pos = {np.round(singular_values(J_pos), 6)}")

# %% [markdown]
# 所以 σ_min 是 **2x3 的 $XZ$ 雅可比矩阵**的最小奇异值（即 3x3 矩阵的 σ_2；原章节的代码正是因此打印 `sv[1]`）。运动平面由关节轴读出；若不指明平面，`sigma_min` 会拒绝含零行的矩阵：

# %%
print("motion plane read from the joint axes:", motion_plane(model, data, joints))
try:
    sigma_min(J_pos)
except ValueError as err:
    print("sigma_min(J_pos) ->", err)
print(f"sigma_min(J_pos, plane='xz') = {sigma_min(J_pos, 'xz'):.5f} m/rad (= sigma_2 of the 3x3 matrix)")

# %% [markdown]
# ## 阻尼最小二乘
#
# 阻尼最小二乘并不执着于精确的步长。它同时最小化跟踪误差和关节运动量：
#
# $$\Delta q = \arg\min_{\Delta q}\; \lVert J \Delta q - \Delta x \rVert^2 + \lambda^2 \lVert \Delta q \rVert^2
# \quad\Longrightarrow\quad \Delta q = J^\mathsf{T} (J J^\mathsf{T} + \lambda^2 I)^{-1} \Delta x ,$$
#
# 其中阻尼 λ 的单位与 σ 相同（m/rad）。只要 λ > 0，这个步长处处存在，在奇异位形上也不例外。从 SVD 的角度看，DLS 把每个 $1/\sigma_i$ 换成
#
# $$\frac{\sigma_i}{\sigma_i^2 + \lambda^2} \;\approx\; \begin{cases} 1/\sigma_i & \sigma_i \gg \lambda \text{ (like pinv)}\\ \sigma_i/\lambda^2 \to 0 & \sigma_i \ll \lambda \text{ (switched off)}\end{cases}$$
#
# ## 自己动手写：pinv 步与 DLS 步
#
# 下面，pinv 步由 SVD 写出（把每个 $u_i \cdot \Delta x$ 除以 $\sigma_i$），DLS 步则按公式用线性方程求解写出。`compare_steps` 在 140 个雅可比矩阵上把它们与库中的 `pinv_step` 和 `dls_step` 对照运行：其中既有 σ_min/σ_max 低至 $10^{-3}$ 的随机矩阵，也有逐渐伸直的三连杆机械臂。把 `lam**2` 改成 `lam` 再运行该单元格：检查结果会指出两者在哪里不一致。后面的扫描图用的就是这两个函数。

# %%
from armbook.exercises.ch07_singularities import compare_steps


def my_pinv_step(J, dx):
    """dq = J+ dx = sum_i (u_i . dx / sigma_i) v_i (rad)."""
    U, sigma, Vt = np.linalg.svd(J, full_matrices=False)
    dq_pinv = Vt.T @ ((U.T @ dx) / sigma)
    return dq_pinv


def my_dls_step(J, dx, lam):
    """dq = J^T (J J^T + lam^2 I)^-1 dx (rad)."""
    JJt_damped = J @ J.T + lam**2 * np.eye(J.shape[0])
    dq_dls = J.T @ np.linalg.solve(JJt_damped, dx)
    return dq_dls


print(compare_steps(my_pinv_step, my_dls_step))

# %% [markdown]
# （这个 `my_pinv_step` 在恰好奇异时会除以 σ = 0；`np.linalg.pinv` 则会丢弃这样的方向，见关于 `rcond` 的深入探讨。）
#
# ## 扫描实验：pinv 发散，DLS 保持平稳
#
# 原章节的实验：在逐渐伸直的过程中，每次都要求 $\Delta x = (0, 0, 0.01)$ m，即再向外伸 1 cm，取 λ = 0.02：

# %%
rows = planar_sweep(model, data, SWEEP_EPS, dx=SWEEP_DX, lam=SWEEP_LAMBDA)
print(format_sweep_table(rows))

# %% [markdown]
# 在 ε = 0.01 时，pinv 步达到 452°，超过一整圈。DLS 很平稳，但并非没有代价：它只完成了这 1 cm 的一部分。

# %%
for r in rows:
    set_q(model, data, joints, near_straight_q(r.eps))
    J_pos, _ = site_jacobian(model, data, "tip", joints)
    reached = (J_pos @ dls_step(J_pos, dx, SWEEP_LAMBDA))[2]
    print(f"eps = {r.eps:<6}: DLS moves the tip {1000 * reached:6.3f} mm of the 10 mm asked for "
          f"({100 * reached / dx[2]:5.1f} %)")

# %% [markdown]
# 这就是其中的取舍：沿着机械臂几乎无法产生的方向，DLS 大多拒绝移动，把剩余误差留给下一次迭代。远离奇异位形时，它的表现与 pinv 相同。
#
# ## 练习 7.1：ε = 0.005 时的 pinv 步
#
# 这是原章节的练习 4：接近伸直时 pinv 步会有多大？在 **ε = 0.005 rad** 处，对 $\Delta x = (0, 0, 0.01)$ m，计算 (1) σ_min（m/rad），(2) pinv 的 $\lVert \Delta q \rVert$，以及 (3) DLS（λ = 0.02）的 $\lVert \Delta q \rVert$（单位 rad，容差 1 %）。单元格里是一个带有两个典型错误的初次尝试；修改它，再运行该单元格。
#
# <details><summary>提示</summary>
#
# 3x3 的 `J_pos` 的三个奇异值中，哪一个在任何位姿下都为零？再看看阻尼项：公式加的是 λ²，而不是 λ。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# my_sigma_min = sigma_min(J_pos, "xz")          # = np.linalg.svd(J_pos, compute_uv=False)[1]
# my_dq_pinv = np.linalg.norm(np.linalg.pinv(J_pos) @ dx)
# my_dq_dls = np.linalg.norm(J_pos.T @ np.linalg.solve(J_pos @ J_pos.T + lam**2 * np.eye(3), dx))
# ```
#
# ε 取表中 0.01 那一行的一半，σ_min 减半，pinv 步加倍。
#
# </details>

# %%
from armbook.exercises.ch07_singularities import check_exercise_7_1

set_q(model, data, joints, near_straight_q(0.005))
J_pos, _ = site_jacobian(model, data, "tip", joints)
lam = 0.02
my_sigma_min = np.linalg.svd(J_pos, compute_uv=False).min()
my_dq_pinv = np.linalg.norm(np.linalg.pinv(J_pos) @ dx)
my_dq_dls = np.linalg.norm(J_pos.T @ np.linalg.solve(J_pos @ J_pos.T + lam * np.eye(3), dx))
print(check_exercise_7_1(my_sigma_min, my_dq_pinv, my_dq_dls))

# %% [markdown]
# ## 两条增益曲线
#
# 对于沿某一个奇异方向、大小为 $|\Delta x|$ 的步长，两种方法分别给出
#
# $$\lVert \Delta q \rVert_{pinv} = \frac{|\Delta x|}{\sigma}, \qquad
# \lVert \Delta q \rVert_{DLS} = \frac{\sigma\,|\Delta x|}{\sigma^2 + \lambda^2} .$$
#
# 由于 $\frac{d}{d\sigma} \frac{\sigma}{\sigma^2+\lambda^2} = \frac{\lambda^2-\sigma^2}{(\sigma^2+\lambda^2)^2}$，DLS 曲线在 $\sigma = \lambda$ 处达到峰值 $|\Delta x| / (2\lambda)$：**DLS 步永远不会比这更大。**

# %%
sigma_star, dq_max = dls_gain_max(SWEEP_LAMBDA, np.linalg.norm(dx))
print(f"lambda = {SWEEP_LAMBDA}: the DLS step peaks at sigma = {sigma_star} m/rad with |dq| = {dq_max:.3f} rad "
      f"({math.degrees(dq_max):.1f} deg)")
print(f"largest DLS step in the table: {max(r.dq_dls for r in rows):.4f} rad")

# %% [markdown]
# 在 200 个 ε 值上，用**你的** `my_pinv_step` 和 `my_dls_step` 测得的结果（粗线）与公式给出的结果（虚线）：

# %%
from armbook.demos.singularity import SweepCurves

curves = SweepCurves(model, data, np.geomspace(1e-4, 1.0, 200), dx=SWEEP_DX, lam=SWEEP_LAMBDA,
                     pinv=my_pinv_step, dls=my_dls_step)
print(f"{len(curves.sigma)} poses, sigma_min from {curves.sigma.min():.2e} to {curves.sigma.max():.3f} m/rad; "
      f"largest DLS step {curves.dls.max():.4f} rad")
curves.view

# %% [markdown]
# pinv 步是一条斜率为 −1 的直线；DLS 步在 σ < λ 时以斜率 +1 上升，在星号处（σ = λ）达到峰值，σ ≫ λ 后与 pinv 直线重合。
#
# ## 练习 7.2：限制步长的阻尼
#
# 控制器每次发送 5 mm 的工具步长，而且无论机械臂多么接近奇异，任何关节步长都不得超过 2°。能保证这一点的**最小** λ（m/rad）是多少？修改占位值，再运行该单元格。
#
# <details><summary>提示</summary>
#
# 在所有 σ 上，DLS 步的最大值是 $|\Delta x|/(2\lambda)$，单位为弧度。令它等于上限即可。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# $\lambda = |\Delta x| / (2\,\Delta q_{max}) = 0.005 / (2 \cdot 0.0349) \approx 0.0716$ m/rad：
#
# ```python
# my_lam = 0.005 / (2 * math.radians(2.0))
# ```
#
# 更大的 λ 同样满足上限，但阻尼超出了需要；原章节给出的常用范围是 0.01 到 0.1。
#
# </details>

# %%
from armbook.exercises.ch07_singularities import check_exercise_7_2

my_lam = 0.005 / (2 * 2.0)
print(check_exercise_7_2(my_lam))

# %% [markdown]
# ## 实时演示：调节 ε 和 λ
#
# 把 ε 拖向 $10^{-4}$，看两个圆点如何分开。视图显示所要求的 1 cm 步长（黑色箭头，放大十倍），以及完整走一步后机械臂将到达的位姿：红色为 pinv，蓝色为 DLS。λ 越大越平稳，但在离奇异位形更远的地方就开始拒绝运动。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.singularity import sweep_explorer

sweep = sweep_explorer(eps=0.01, lam=SWEEP_LAMBDA)
sweep.offline("eps", np.geomspace(1.0, 1e-4, 25), title="Straighten the arm: ε from 1 to 1e-4 rad (λ = 0.02)",
              hold={"lam": SWEEP_LAMBDA})
sweep.offline("lam", np.linspace(0.005, 0.1, 20), title="Change the damping λ at ε = 0.01 rad", hold={"eps": 0.01})
sweep

# %% [markdown]
# ## 切换到 DLS，以及随 σ_min 自适应的阻尼
#
# 固定的 λ 即使在远离任何奇异位形的地方也会损失精度，而那里 pinv 本可以是精确的。有两种利用 σ_min 的改进办法：
#
# * **切换**（`switched_step`）：σ_min ≥ σ₀ 时用 pinv，低于 σ₀ 时用 DLS。步长在 σ₀ 处会跳变。
# * **自适应**（`adaptive_damping`）：σ₀ 以上不加阻尼，σ₀ 以下阻尼随 σ_min 减小而平滑增大（即 Nakamura 与 Hanafusa 1986 年规则的 σ_min 形式，与 Chiaverini、Siciliano 和 Egeland 1994 年的用法相同）：
#
# $$\lambda^2 = \begin{cases}\lambda_{max}^2 \left(1 - (\sigma_{min}/\sigma_0)^2\right) & \sigma_{min} < \sigma_0\\ 0 & \text{otherwise.}\end{cases}$$
#
# 在扫描（另加 ε = 1 和 0.5）上取 σ₀ = 0.04、λ_max = 0.02 m/rad，步长大小与线性任务误差 $\lVert J\Delta q - \Delta x \rVert$ 如下：

# %%
print("the rule's lambda at sigma_min = 0, 0.02, 0.04 m/rad:",
      ", ".join(f"{adaptive_damping(s, ADAPTIVE_THRESHOLD, SWEEP_LAMBDA):.4f}" for s in (0.0, 0.02, 0.04)), "m/rad")
strategies = strategy_sweep(model, data, lam=SWEEP_LAMBDA, threshold=ADAPTIVE_THRESHOLD, lam_max=SWEEP_LAMBDA)
print(format_strategy_table(strategies))
print(f"pinv's task error is at most {max(r.error['pinv'] for r in strategies):.1e} m in every row")
steppers = {"pinv": lambda J: pinv_step(J, dx_xz), "fixed DLS": lambda J: dls_step(J, dx_xz, SWEEP_LAMBDA),
            "switch": lambda J: switched_step(J, dx_xz, ADAPTIVE_THRESHOLD, SWEEP_LAMBDA),
            "adaptive": lambda J: adaptive_dls_step(J, dx_xz, ADAPTIVE_THRESHOLD, SWEEP_LAMBDA)}
print(f"over the {len(curves.J)} poses of the sweep plot (neighbours 5 % apart in eps):")
for name, step in steppers.items():
    norms = np.array([np.linalg.norm(step(J)) for J in curves.J])
    print(f"  {name:>9}: largest |dq| {norms.max():7.3f} rad; largest change between neighbouring poses "
          f"{100 * np.max(np.abs(np.diff(norms)) / norms[1:]):3.0f} %")

# %% [markdown]
# 在 σ₀ 以上（ε = 1 和 0.5），自适应步*就是* pinv 步，而固定 λ 分别损失了 0.243 mm 和 0.904 mm；当 ε ≤ 0.01 时，两种阻尼步完全相同。硬切换在相邻位姿之间跳变 16 %（平滑的方法为 5 %）；自适应步的最大值为 0.288 rad，与固定 DLS 的 0.249 rad 相差不远。自适应的代价是每一步多做一次 SVD。
#
# ## 练习 7.3：ε = 0.2 时的自适应 λ
#
# 在 ε = 0.2 rad 处，取 σ₀ = 0.04、λ_max = 0.02 m/rad：该规则给出的 λ 是多少？对 $\Delta x = (0, 0, 0.01)$ m，自适应步有多大（$\lVert \Delta q \rVert$，rad）？修改初次尝试，再运行该单元格。
#
# <details><summary>提示</summary>
#
# σ_min 取平面内的那个（`planar_jacobian`）。规则给出的是 λ²，而不是 λ。然后用这个 λ 计算 DLS 步。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# J, _ = planar_jacobian(model, data, near_straight_q(0.2))
# s = singular_values(J)[-1]                                # 0.0253 m/rad，低于 sigma_0
# my_lam = 0.02 * math.sqrt(1 - (s / 0.04) ** 2)            # = adaptive_damping(s, 0.04, 0.02)
# my_dq = np.linalg.norm(dls_step(J, dx_xz, my_lam))
# ```
#
# </details>

# %%
from armbook.exercises.ch07_singularities import check_exercise_7_3

J, _ = planar_jacobian(model, data, near_straight_q(0.2))
s = singular_values(J)[-1]
my_lam = 0.02**2 * (1 - (s / 0.04) ** 2)
my_dq = np.linalg.norm(dls_step(J, dx_xz, 0.02))
print(check_exercise_7_3(my_lam, my_dq))

# %% [markdown]
# ## 恰好奇异反而比接近奇异更安静
#
# 在 ε = 0 时，σ_2 恰好为零，`np.linalg.pinv` 沿丢失的方向**不**给出任何运动：它把所有 $\sigma_i \le \text{rcond} \cdot \sigma_{max}$ 都当作零。只差一丝，σ_2 就高于这个截断阈值，步长随之大得惊人：

# %%
for e in (0.0, 1e-12, 1e-9, 1e-6):
    J, _ = planar_jacobian(model, data, near_straight_q(e))
    print(f"eps = {e:<6g}: sigma_2 = {singular_values(J)[-1]:.2e} m/rad, |dq| pinv = "
          f"{np.linalg.norm(pinv_step(J, dx_xz)):.3g} rad, DLS = {np.linalg.norm(dls_step(J, dx_xz, SWEEP_LAMBDA)):.2g} rad")

# %% [markdown]
# 接近奇异时，pinv 为 1 cm 的位移下达接近 $10^{11}$ rad 的指令。真实的机械臂从来不会*恰好*奇异，噪声总让它处于“接近”奇异的状态：这才是危险的情形。
#
# ## 六轴机械臂的三种奇异位形
#
# 六轴机械臂（`models/arm6.xml`）具有带球面腕的机械臂的三种经典奇异位形；其 6x6 矩阵 $[J_{pos}; J_{rot}]$ 的一个零奇异值意味着丢失了一个**运动旋量**（twist）。
#
# * **边界奇异**（boundary）：上臂与前臂共线。*不是* $J_3 = 0$：腕部中心位于距肘关节轴 $(-0.28, 0, 0.03)$ m 处，因此二者在 $J_3 = \operatorname{atan2}(0.28, 0.03)$ 时才共线。
# * **腕部奇异**（wrist）：$J_5 = 0$，此时 $J_4$ 与 $J_6$ 的轴线重合。
# * **肩部奇异**（shoulder）：腕部中心位于 $J_1$ 轴上，此时 $J_1$ 只能让它原地打转。
#
# 这些位姿由机械臂的几何参数算出（见深入探讨）。下面给出每个位姿处的六个奇异值，以及某个关节偏离时 σ_min 的变化：

# %%
from armbook.studies.ch07_singularities import arm6_sigma, arm6_singular_poses

arm, arm_data = load("arm6")
arm_joints = path_joints(arm, "end_effector")  # j1..j6

poses = arm6_singular_poses(arm)
for kind, pose in poses.items():
    sigma = arm6_sigma(arm, arm_data, pose.q)
    wc = arm_data.xpos[arm.body("link4").id].copy()
    away = []
    for offset_deg in (1.0, 5.0, 10.0):
        q = pose.q.copy()
        q[pose.joint] += math.radians(offset_deg)
        away.append(f"{offset_deg:g} deg: {arm6_sigma(arm, arm_data, q)[-1]:.4f}")
    print(f"{kind:>8}: q = {np.round(np.degrees(pose.q), 2)} deg")
    print(f"          {pose.why}; wrist centre {np.round(wc, 4) + 0.0} m")
    print(f"          sigma = {np.array2string(sigma, precision=3, suppress_small=True)}, "
          f"sigma_min below 1e-15: {sigma[-1] < 1e-15}")
    print(f"          moving j{pose.joint + 1} away -> sigma_min at {', '.join(away)}")

# %% [markdown]
# σ_6 在舍入误差范围内为零，并大致与偏离该位姿的距离成正比地增大；其余五个奇异值变化平缓。一个奇异位形只损失一个方向。
#
# ## 实时演示：让机械臂穿过每种奇异位形
#
# 滑块让一个关节转过奇异位姿。图中画出六个奇异值，σ_6 为红色；视图在 TCP 处画出丢失的运动旋量（红色：线速度部分；蓝色：角速度部分的轴线）。读数栏打印出它，即 $u_{min}$，以及 $v_{min}$，即不产生任何效果的关节运动。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.singularity import arm6_singularity_explorer

boundary_demo = arm6_singularity_explorer("boundary")
boundary_demo.offline("offset", np.linspace(-20, 20, 17), title="Boundary: move J3 through the outstretched pose")
boundary_demo

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
wrist_demo = arm6_singularity_explorer("wrist")
wrist_demo.offline("offset", np.linspace(-20, 20, 17), title="Wrist: move J5 through 0 (J4 and J6 aligned)")
wrist_demo

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
shoulder_demo = arm6_singularity_explorer("shoulder")
shoulder_demo.offline("offset", np.linspace(-20, 20, 17), title="Shoulder: move J2 so the wrist centre crosses the J1 axis")
shoulder_demo


# %% [markdown]
# ## 练习 7.4：判断奇异类型
#
# 下面第一个单元格列出 arm6 的五个位姿：每一个分别属于 `"boundary"`（边界）、`"wrist"`（腕部）还是 `"shoulder"`（肩部）奇异，或者 `"none"`（非奇异）？所需的计算就在那个单元格里完成；第二个单元格是一个仅凭关节值下判断的初次尝试。修改它，再运行该单元格。
#
# <details><summary>提示</summary>
#
# `arm6_sigma(arm, arm_data, q)[-1]` 可以区分奇异与非奇异。然后再看：$J_5 = 0$ 吗？前臂与上臂共线吗（$J_3 \approx 83.9°$，而不是 0）？腕部中心（body `link4`，`arm_data.xpos`）是否位于 $J_1$ 轴上，即穿过基座的竖直线上？
#
# </details>
#
# <details><summary>参考答案</summary>
#
# `["none", "shoulder", "wrist", "boundary", "none"]`。位姿 1 的 $J_3 = 0$，对这台机械臂而言并不是伸直状态；位姿 2 的腕部中心在 $J_1$ 轴上（无论 $J_1$ 取何值）；位姿 5 的 $J_4 = J_6 = 0$，这并不是腕部奇异（$J_5 = 0$ 才是）。
#
# </details>

# %%
from armbook.exercises.ch07_singularities import check_exercise_7_4, exercise_7_4_poses

for k, (q, _) in enumerate(exercise_7_4_poses(), 1):
    print(f"pose {k}: q = {np.round(np.degrees(q), 2) + 0.0} deg")

# %%
my_kinds = ["boundary", "none", "wrist", "boundary", "wrist"]
print(check_exercise_7_4(my_kinds))

# %% [markdown]
# ## 常见问题与对策
#
# | 现象 | 可能的原因 | 怎么办 |
# |---|---|---|
# | 关节被要求转动整圈 | 在奇异位形附近使用了普通的伪逆 | 使用 DLS（此处 λ ≈ 0.02 m/rad） |
# | 平面机械臂在每个位姿下都触发 σ_min 警告 | 3x3 的 $J_{pos}$ 含有零行 | `sigma_min(J, plane="xz")` |
# | DLS 停在目标之前 | 目标位于工作空间边界上 | 先检查可达性 |
# | DLS 在远离奇异位形处也略有偏差 | 固定的 λ 对每个方向都加了阻尼 | `adaptive_damping` |
# | `det(J Jᵀ) ≈ 0` 难以设定阈值 | 它是所有 $\sigma_i^2$ 的乘积，并且带有单位 | 改为检验 σ_min 或 σ_min/σ_max |
#
# ## 自我检测
#
# 1. 为什么平面机械臂的 3x3 位置雅可比矩阵的第三个奇异值总是 0？为什么这并不意味着该机械臂总处于奇异位形？
# 2. 在 σ = λ/10 时，DLS 步比 σ = λ 时大还是小？σ = 10λ 时呢？
# 3. 对于 1 cm 的工具步长，λ = 0.05 m/rad 的 DLS 最多能下达多大的关节步长？
# 4. 在恰好奇异的位形上，`np.linalg.pinv` 沿丢失的方向不给出任何运动。为什么这在实践中并不令人安心？
# 5. 当 σ_min ≥ σ₀ 时，自适应阻尼做了什么？为什么在那里它比固定的 λ 更好？
# 6. 对球面腕而言，在腕部奇异处哪种关节组合什么也不做？
#
# <details><summary>答案</summary>
#
# 1. 所有关节都绕 $Y$ 轴转动，因此没有关节能使末端沿 $Y$ 运动：$y$ 行在结构上恒为零。奇异关心的是在平面*之内*丢失方向，所以 σ_min 是 2x3 的 $XZ$ 雅可比矩阵的最小奇异值（即 3x3 矩阵的 σ_2）。
# 2. 两种情况下都更小：$\sigma/(\sigma^2+\lambda^2)$ 在 σ = λ 处达到峰值。在 λ/10 和 10λ 处，它都等于 $\frac{10}{101\lambda}$，约为峰值 $\frac{1}{2\lambda}$ 的五分之一。
# 3. $|\Delta x|/(2\lambda) = 0.01/0.1 = 0.1$ rad。
# 4. 真实的机械臂从来不会恰好奇异；只差一丝时，σ 很小但高于 rcond 截断阈值，步长便极其巨大。而且截断阈值还会让指令在 σ 越过它时发生跳变。
# 5. 它取 λ = 0，即精确的 pinv 步：在机械臂条件良好的地方没有任务误差，只在奇异区域内才加阻尼。
# 6. $J_4$ 与 $J_6$ 以大小相等、方向相反的角度转动（在 $J_5 = 0$ 时它们的轴线重合）。
#
# </details>
#
# ## 小结
#
# * 在奇异位形上，某个 σ_i 为 0；在其附近，该方向需要 1/σ_i 量级的关节运动。
# * 伪逆把每个分量除以对应的 σ，在接近奇异时发散，这正是危险的情形。
# * 对于平面机械臂，σ_min 是平面内各行的最小奇异值。
# * DLS，即 $\Delta q = J^\mathsf{T}(JJ^\mathsf{T} + \lambda^2 I)^{-1}\Delta x$，把 1/σ 换成 σ/(σ²+λ²)：远离奇异位形时是精确的，靠近时自动关闭，且永远不超过 $|\Delta x|/(2\lambda)$。
# * 随 σ_min 自适应的阻尼在 σ_min < σ₀ 之外是精确的，在其内部平滑增大；硬切换则会跳变。
# * 带球面腕的机械臂有边界奇异（伸直）、腕部奇异（$J_5 = 0$）和肩部奇异（腕部中心位于 $J_1$ 轴上）。

# %% [markdown]
# ## 深入探讨：核对扫描数据
#
# *原章节的数据与本书数据的对照，以及实测步长与增益公式的对照；本书其余部分不依赖于此。*
#
# 原章节的表格把扫描结果取得更粗（pinv 为 2.63、26.3、78.9 rad；DLS 为 0.205、0.226、0.092、0.032、0.010、0.003 rad）：数值是一致的。换算成圈数，并逐个关节来看：

# %%
for r in rows:
    if r.eps in (0.01, 0.001):
        set_q(model, data, joints, near_straight_q(r.eps))
        J_pos, _ = site_jacobian(model, data, "tip", joints)
        largest = np.abs(pinv_step(J_pos, dx)).max()
        print(f"eps = {r.eps}: |dq| pinv = {r.dq_pinv:.3f} rad = {r.dq_pinv_deg:.0f} deg = {r.pinv_turns:.2f} turns; "
              f"the largest single joint moves {largest:.3f} rad ({math.degrees(largest):.0f} deg)")

# %% [markdown]
# 在 ε = 0.01 时，pinv 步按向量范数计为 1.26 圈（原章节说“一圈半”，夸大了），在 ε = 0.001 时为 12.55 圈（原章节说“≈ 12”）。
#
# 原章节的练习是针对**二连杆**机械臂表述的，但其答案（σ ≈ 0.0013，7.89 rad）却是三连杆机械臂在 ε = 0.01 时的结果。二连杆机械臂（`planar_2link.xml`，连杆长 0.3 m 和 0.25 m）给出的数据相近但不相同：

# %%
arm2, data2 = load("planar_2link")
for q in ([0.01, -0.01], [0.01, 0.0]):
    J2, _ = planar_jacobian(arm2, data2, q)
    print(f"2-link at q = {q}: sigma_min = {singular_values(J2)[-1]:.5f} m/rad, |dq| pinv = "
          f"{np.linalg.norm(pinv_step(J2, dx_xz)):.3f} rad, DLS = {np.linalg.norm(dls_step(J2, dx_xz, 0.02)):.4f} rad")

# %% [markdown]
# 增益公式适用于 Δx 沿丢失方向的分量 $|u_{min} \cdot \Delta x|$；如果直接用整个 1 cm，在 σ_min 最大的地方会有明显偏差，因为这时 Δx 有一部分沿 $u_1$ 方向。在扫描图的 200 个位姿上：

# %%
from armbook.singularity import dls_gain, pinv_gain

rel = lambda measured, analytic: np.max(np.abs(measured - analytic) / measured)  # noqa: E731
print(f"worst relative difference, measured vs analytic with |u_min . dx|: "
      f"pinv {rel(curves.pinv, pinv_gain(curves.sigma, curves.dx_lost)):.1e}, "
      f"DLS {rel(curves.dls, dls_gain(curves.sigma, SWEEP_LAMBDA, curves.dx_lost)):.1e}")
print(f"the same with the whole |dx| = 0.01 m: "
      f"pinv {rel(curves.pinv, pinv_gain(curves.sigma, 0.01)):.1e}, "
      f"DLS {rel(curves.dls, dls_gain(curves.sigma, SWEEP_LAMBDA, 0.01)):.1e}")

# %% [markdown]
# ## 深入探讨：rcond 截断阈值
#
# *`np.linalg.pinv` 中的 `rcond` 在奇异位形附近起什么作用，以及为什么它不能代替阻尼；本书其余部分不依赖于此。*
#
# 更大的 `rcond` 会移动截断阈值。下面是几个不同取值下 $\lVert\Delta q\rVert_{pinv}$ 随 ε 的变化：每条曲线都沿着 $1/\sigma$ 直线走，直到 $\sigma_{min}$ 低于 rcond·σ_max，然后**骤降**到几乎为零。

# %%
from armbook.plots import FigureView

eps_fine = np.geomspace(1e-16, 1.0, 400)
jacobians = [planar_jacobian(model, data, near_straight_q(e))[0] for e in eps_fine]
sigma_max = singular_values(jacobians[0])[0]
rcond_plot = FigureView(figsize=(5.2, 3.4))
ax = rcond_plot.ax
for k, rcond in enumerate((1e-15, 1e-9, 1e-4, 1e-2)):
    norms = np.array([np.linalg.norm(pinv_step(J, dx_xz, rcond=rcond)) for J in jacobians])
    cut = np.flatnonzero(np.array([singular_values(J)[-1] for J in jacobians]) > rcond * sigma_max)[0]
    ax.plot(eps_fine, np.maximum(norms, 1e-30), lw=1.8, color=f"C{k}", label=f"rcond = {rcond:g}")
    print(f"rcond = {rcond:<6g}: cut below eps = {eps_fine[cut]:.1e} rad; last step before the cut "
          f"{norms[cut]:.3g} rad (|dx|/(rcond sigma_max) = {0.01 / (rcond * sigma_max):.3g}), "
          f"first after it {norms[cut - 1]:.2g} rad")
ax.plot(eps_fine, [np.linalg.norm(dls_step(J, dx_xz, SWEEP_LAMBDA)) for J in jacobians], "k--", lw=1.2,
        label="DLS, λ = 0.02")
ax.set(xscale="log", yscale="log", ylim=(1e-10, 1e15), xlabel="ε [rad]", ylabel="‖Δq‖ [rad]",
       title="pinv with a cut-off: a jump, not a limit")
ax.grid(True, lw=0.3)
ax.legend(fontsize=7, loc="upper right")
rcond_plot

# %% [markdown]
# `rcond` 确实限制了 pinv 步，大约限制在 $|\Delta x| / (\text{rcond}\cdot\sigma_{max})$，但靠的是突然关闭一个方向：位姿跨过截断阈值时哪怕只变化一点点，指令也会从“很大”翻转为“完全没有”，这本身就是一次冲击。DLS（虚线）不需要截断阈值：它的增益平滑地趋于零，且永远不超过 $|\Delta x|/(2\lambda)$。
#
# ## 深入探讨：由几何参数求 arm6 的奇异位姿
#
# *三种奇异位姿是如何算出来的，以及每种位姿下究竟丢失了什么；本书其余部分不依赖于此。*
#
# 每根连杆的角度从 $+Z$ 起朝 $+X$ 方向度量（绕 $+Y$ 的旋转关节正是这样使它转动），其值由模型读出：

# %%
from armbook.singularity import shift_reference, twist_jacobian
from armbook.studies.ch07_singularities import arm_plane_geometry

geometry = arm_plane_geometry(arm)
geometry = arm_plane_geometry(arm)
j3_range = [math.degrees(v) for v in (arm_joints[2].lower, arm_joints[2].upper)]
print(f"upper arm J2 -> J3: {geometry.upper_length:.3f} m at {math.degrees(geometry.upper_angle):.2f} deg")
print(f"forearm   J3 -> wrist centre: {geometry.fore_length:.4f} m at {math.degrees(geometry.fore_angle):.2f} deg "
      "(atan2(-0.28, 0.03))")
print(f"in line (outstretched): J3 = {math.degrees(geometry.j3_outstretched):.2f} deg; "
      f"folded back: J3 = {math.degrees(geometry.j3_folded):.2f} deg; J3 range [{j3_range[0]:.0f}, {j3_range[1]:.0f}] deg")
j3_scan = np.radians(np.linspace(j3_range[0], j3_range[1], 25601))
reach = [np.linalg.norm(geometry.wrist_centre_xz(0.0, j3)) for j3 in j3_scan]
print(f"check: the wrist centre is farthest from the shoulder ({max(reach):.4f} m = "
      f"{geometry.upper_length:.3f} + {geometry.fore_length:.4f}) at J3 = {math.degrees(j3_scan[np.argmax(reach)]):.2f} deg")


# %% [markdown]
# 所以伸直位姿为 $J_3 = \operatorname{atan2}(0.28, 0.03) \approx 83.9°$，而折叠的边界奇异位于肘关节的运动范围之外。肩部奇异位姿则是在 $J_2 = 0.6$ rad 时对 $J_3$ 求解 $L_u \sin(J_2 + \alpha_u) + L_f \sin(J_2 + J_3 + \alpha_f) = 0$ 得到的。
#
# **丢失了什么。** 左奇异向量 $u_{min}$ 是工具再也无法产生的运动旋量；右奇异向量 $v_{min}$ 是完全不产生任何效果的关节运动。在 TCP 处表示时，这个运动旋量把平移和一个小转动混在一起；改为以腕部中心为参考点（同一刚体，因此 $v' = v + \omega \times r$，见 `shift_reference`），三种情形中有两种变成纯平移：

# %%
show = lambda v: np.round(v, 3) + 0.0  # noqa: E731  (+ 0.0 turns a noise-level -0.0 into 0.0)
for kind, pose in poses.items():
    set_q(arm, arm_data, arm_joints, pose.q)
    J6 = twist_jacobian(arm, arm_data)
    r = arm_data.xpos[arm.body("link4").id] - arm_data.site_xpos[arm.site("end_effector").id]
    _, u_tcp, v_min = lost_direction(J6)
    s_wc, u_wc, _ = lost_direction(shift_reference(J6, r))
    print(f"{kind:>8}: u_min at the TCP  (v; w) = {show(u_tcp)}")
    print(f"          u_min at the wrist centre = {show(u_wc)} (sigma_min still below 1e-15: {s_wc < 1e-15})")
    print(f"          v_min (j1..j6) = {show(v_min)}")
set_q(arm, arm_data, arm_joints, poses["boundary"].q)
mujoco.mj_kinematics(arm, arm_data)
line = arm_data.xpos[arm.body("link4").id] - arm_data.xpos[arm.body("link2").id]
print(f"boundary: the shoulder -> wrist centre line is {show(line / np.linalg.norm(line))}")
set_q(arm, arm_data, arm_joints, poses["wrist"].q)
mujoco.mj_kinematics(arm, arm_data)
n = np.cross(arm_data.xaxis[arm.joint("j4").id], arm_data.xaxis[arm.joint("j5").id])
r = arm_data.xpos[arm.body("link4").id] - arm_data.site_xpos[arm.site("end_effector").id]
_, u_wrist, _ = lost_direction(shift_reference(twist_jacobian(arm, arm_data), r))
print(f"wrist: J4 axis x J5 axis = {show(n / np.linalg.norm(n))}; angular part of u_min at the "
      f"wrist centre, normalised = {show(u_wrist[3:] / np.linalg.norm(u_wrist[3:]))}")

# %% [markdown]
# * **边界奇异**：丢失的运动旋量是沿肩部到腕部中心连线的平移（比较打印出的两个方向；奇异向量的符号是任意的）：机械臂无法再变长。$v_{min}$ 弯曲肘关节（$J_3$），同时 $J_2$ 和 $J_5$ 进行补偿，这一运动在一阶近似下什么也不移动。
# * **腕部奇异**：$v_{min}$ 是 $J_4$ 与 $J_6$ 大小相等、方向相反的转动（$\pm 0.707$）。以腕部中心为参考点时，丢失运动旋量的角速度部分是绕 $J_4 \times J_5$ 的转动，也就是腕部唯一无法绕之转动的轴；臂部关节只有在让腕部中心同时平移的情况下才能产生这一转动，因此该向量是混合的。
# * **肩部奇异**：腕部中心无法侧向移动，即无法离开机械臂所在的竖直平面（此处为 $\pm Y$ 方向）：唯一能把它推向那里的 $J_1$ 只会让它原地打转。$v_{min}$ 是 $J_1$ 加上 $J_4$ 与 $J_6$ 的组合运动，后两者抵消了姿态变化。

# %% [markdown]
# ## 深入探讨：`compute_uv=False` 真的“快好几倍”吗？
#
# *对原章节中一个说法的计时检验；本书其余部分不依赖于此。*
#
# 检验奇异只需要 σ，而 `np.linalg.svd(J, compute_uv=False)` 会跳过 $U$ 和 $V$ 的计算。原章节说这样会快好几倍。下面的单元格在本章用到的矩阵尺寸上对两者计时；计时结果每次运行都不同，所以测试不比较它的输出，`benchmarks/singularity_sweep.py` 会更仔细地做同样的测量。

# %%
# NBVAL_IGNORE_OUTPUT
# why: timing measurement, varies from run to run
import timeit

ratios = {}
for shape in ((2, 3), (3, 3), (3, 6), (6, 6)):
    M = np.random.default_rng(0).standard_normal(shape)
    full, values = [], []
    for _ in range(15):  # alternate the two, keep the fastest run of each (the least disturbed)
        full.append(timeit.timeit(lambda: np.linalg.svd(M), number=300))
        values.append(timeit.timeit(lambda: np.linalg.svd(M, compute_uv=False), number=300))
    ratios[shape] = min(full) / min(values)
print(", ".join(f"{a}x{b}: {r:.1f}x" for (a, b), r in ratios.items()), "(time with U, V / time without)")
worst, best = min(ratios.values()), max(ratios.values())
if worst >= 3:
    verdict = "several times faster (3x or more) on every size"
elif worst > 1 and best < 3:
    verdict = "faster on every size, but by less than 3x: not 'several times'"
else:
    verdict = f"mixed: from {worst:.1f}x to {best:.1f}x"
print("verdict:", verdict)

# %% [markdown]
# 在我们的运行中（这里和基准测试中），跳过 $U$ 和 $V$ 确实有帮助，但在每种尺寸上都不到 3 倍：对这么小的矩阵，大部分时间是函数调用的固定开销，两种做法都要付出。这是个好习惯，但在这些尺寸下“快好几倍”言过其实。6x6 矩阵的 SVD 只需几微秒，比机械臂的一步“雅可比矩阵加 DLS”还要快（基准测试会同时打印两者）。
