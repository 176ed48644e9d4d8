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
# [English](../09_redundancy.ipynb) · **中文**

# %% [markdown]
# # 9 · 冗余与零空间
#
# **学习目标。** 学完本章，你能够
#
# 1. 数出一个任务留下多少个多余的关节方向（$n - \operatorname{rank} J$），并说出它们能用来做什么；
# 2. 亲手构造零空间投影矩阵 $N = I - J^+J$，并用真正可能失败的测试检验它的性质；
# 3. 用两种方式把一个次要目标（让关节远离限位）加进逆运动学的迭代步，并解释为什么朴素地相加会让工具停在离目标还有一段距离的地方，以及差多少；
# 4. 在我们自己的机械臂上检验原章节的说法：“末端停在离目标约 6.5 cm 处”；
# 5. 在工具保持不动的情况下让机械臂沿零空间运动（自运动），并防止工具漂移。
#
# 当机械臂的自由度多于任务所约束的数目时，它对这个任务就是**冗余的**（redundant）：工具*位置*固定三个数，而 arm6 有六个关节；平面三连杆臂的末端在其平面内固定两个数，却有三个关节。于是同一个目标有无穷多个解，我们可以从中挑一个还能把别的事情做好的，比如远离关节限位。

# %%
from armbook.language import set_language

set_language("zh")

# %%
from collections import Counter

import numpy as np

# Built on armbook.redundancy, armbook.self_motion (this chapter's concept modules)
from armbook.fk import KinematicChain
from armbook.models import load
from armbook.redundancy import degree_of_redundancy, nullspace_projector
from armbook.self_motion import SelfMotion

arm, arm_data = load("arm6")
planar, planar_data = load("planar_3link")
arm_task = SelfMotion(arm, "end_effector")     # the tool position: 3 rows, 6 joints
planar_task = SelfMotion(planar, "tip", plane="xz")  # the tip in the XZ plane: 2 rows, 3 joints
rng = np.random.default_rng(0)
for label, task in [("arm6, tool position", arm_task), ("planar 3-link, tip in XZ", planar_task)]:
    Q = rng.uniform(task.lower, task.upper, size=(500, task.n))
    counts = Counter(degree_of_redundancy(task.jacobian(q)) for q in Q)
    print(f"{label:<25} n = {task.n} joints, J is {task.jacobian(Q[0]).shape}: "
          f"n - rank J over 500 random q = {dict(sorted(counts.items()))}")

# %% [markdown]
# 在各 500 个随机构型上，这个数从不变化：arm6 有三个多余的关节方向，平面臂有一个。（在奇异位形处秩会下降、这个数会变大；随机采样几乎不可能恰好落在奇异位形上。）
#
# arm6 的三个方向中有一个很特殊：工具中心点位于 J6 的轴线上，所以转动 J6 只会让夹爪自转，而不会移动这个点。位置雅可比矩阵中 J6 对应的列处处为零：

# %%
J6_column = np.array([arm_task.jacobian(q)[:, 5] for q in rng.uniform(arm_task.lower, arm_task.upper, size=(200, 6))])
print(f"largest |entry| of the J6 column of J_pos over 200 random q: below 1e-12 m/rad: {np.abs(J6_column).max() < 1e-12}")

# %% [markdown]
# ## 练习 9.1：多余的关节
#
# 对下面每个任务，有多少个独立的关节运动不改变它，即 $n - \operatorname{rank} J$ 是多少？
#
# * (a) arm6，工具位置（3 个数），在 $q = (40, -60, 100, 30, -70, 0)$° 处；
# * (b) arm6，工具位置和姿态（6 个数），在同一个 $q$ 处；
# * (c) 同样的 6 个数的任务，在 $q = (40, -60, 100, 30, 0, 0)$° 处，即 $j_5 = 0$；
# * (d) 平面三连杆臂，末端在 XZ 平面内（2 个数），在 $q = 0$ 处竖直伸直。
#
# 先推理，再用 `degree_of_redundancy(J)` 验证（各个雅可比矩阵见参考答案）。单元格里是一个典型的初次尝试；修改后再运行一次。
#
# <details><summary>提示</summary>
#
# $n - m$（关节数减去任务分量数）只在 $J$ 满秩 $m$ 时才对。四个构型中有两个是奇异的：$j_5 = 0$ 时两个腕部轴线重合；伸直的平面臂只能让末端横向移动。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# (a) 3，(b) 0，(c) 1（腕部奇异：J4 和 J6 绕同一条直线转动，所以 6 × 6 的 $J$ 秩为 5），(d) 2（三列都沿 $x$ 方向：秩为 1）。
#
# ```python
# from armbook.arm import ArmState
# arm6_state = ArmState.load("arm6")
# counts = [degree_of_redundancy(arm_task.jacobian(np.radians([40, -60, 100, 30, -70, 0])))]
# for q_deg in ([40, -60, 100, 30, -70, 0], [40, -60, 100, 30, 0, 0]):
#     arm6_state.update(np.radians(q_deg))
#     counts.append(degree_of_redundancy(arm6_state.twist_jacobian()))
# counts.append(degree_of_redundancy(planar_task.jacobian(np.zeros(3))))
# ```
#
# </details>

# %%
from armbook.exercises.ch09_redundancy import check_exercise_9_1

my_spare = [3, 0, 0, 1]  # joints minus task numbers, n - m, for (a) to (d)
print(check_exercise_9_1(my_spare))

# %% [markdown]
# ## 零空间及其投影矩阵
#
# 不改变任务的关节运动，即 $J\,\Delta q = 0$ 的解，构成 $J$ 的**零空间**（null space）。矩阵
#
# $$N = I - J^+ J \qquad (n \times n)$$
#
# 其中 $J^+$ 是伪逆。它接受任意关节向量 $z$，只保留其零空间部分：$J^+J$ 是到 $J$ 的行空间（*会*移动工具的关节运动）上的投影矩阵，$N$ 则是剩下的部分。因此对每个 $z$ 都有
#
# * $J N z = 0$：投影后的运动不移动工具（一阶近似下）；
# * $N N = N$：投影两次与投影一次相同；
# * $N^\top = N$：这是正交投影，$Nz$ 是零空间中*最接近* $z$ 的向量；
# * $\operatorname{rank} N = \operatorname{trace} N = n - \operatorname{rank} J$。
#
# 库函数 `nullspace_projector` 会把结果与其转置取平均，所以检验*它*的对称性什么也证明不了。下面的单元格自己构造 $I - J^+J$，不做任何对称化；旁边再放一个带常见错误的相似矩阵 $I - J^\top J$，并打印 $JN$、$NN - N$ 和 $N - N^\top$ 的最大元素：

# %%
for label, task in [("arm6", arm_task), ("planar 3-link", planar_task)]:
    q = rng.uniform(task.lower, task.upper)
    J = task.jacobian(q)
    N_raw = np.eye(task.n) - np.linalg.pinv(J) @ J  # I - J⁺J, computed here, not symmetrised
    look_alike = np.eye(task.n) - J.T @ J            # the slip: Jᵀ in place of J⁺
    for name, M in [("I - J⁺J", N_raw), ("I - JᵀJ", look_alike)]:
        print(f"{label:<14} {name}: max|J N| = {np.abs(J @ M).max():.0e}, max|N N - N| = {np.abs(M @ M - M).max():.0e}, "
              f"max|N - Nᵀ| = {np.abs(M - M.T).max():.0e}, trace = {np.trace(M):.3f}")

# %% [markdown]
# 对 $I - J^+J$，三项都只是舍入误差，迹等于多余方向的个数：它不移动工具，是投影，而且是正交投影（这里才是真正的检验：$J^+J$ 之所以对称，只是因为 $J^+$ 是右伪逆）。那个相似矩阵对任何 $J$ 都严格对称，所以单看对称性说明不了什么；另外两项检验它都差了几个数量级。
#
# ## 练习 9.2：一个自运动方向
#
# 平面三连杆臂处于 $q = (20, -50, 80)$°。它的末端任务有一个多余方向。求出满足 $\Delta q_1 > 0$、且不移动末端（$J\,\Delta q = 0$）的**单位**关节方向 $\Delta q$。单元格里是一个初次尝试；修改后再运行一次。
#
# <details><summary>提示</summary>
#
# 取任意一个带零空间分量的关节向量，例如 $z = (1, 0, 0)$，用此 $q$ 处的 $N$ 投影，再除以范数。`planar_task.jacobian` 需要的是弧度。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# q_ex = np.radians(EXERCISE_9_2["q_deg"])
# dq_self = nullspace_projector(planar_task.jacobian(q_ex)) @ np.array([1.0, 0.0, 0.0])
# dq_self /= np.linalg.norm(dq_self)          # 约为 (0.547, -0.824, -0.148)
# ```
#
# </details>

# %%
from armbook.exercises.ch09_redundancy import EXERCISE_9_2, check_exercise_9_2

q_ex = np.array(EXERCISE_9_2["q_deg"])  # (20, -50, 80) deg
dq_self = nullspace_projector(planar_task.jacobian(q_ex)) @ np.array([1.0, 0.0, 0.0])
dq_self /= np.linalg.norm(dq_self)
print(check_exercise_9_2(dq_self))

# %% [markdown]
# ## 加入次要目标的两种方式
#
# 原章节的次要目标把每个关节拉向其范围的中点：
#
# $$b = k\,(q_c - q), \qquad q_c = \tfrac12 (q_{min} + q_{max}), \qquad k = 0.05$$
#
# （原章节项目中为 `IK_CENTER_BIAS = 0.05`；$b$ 的单位是 rad。）第 8 章的逆运动学迭代朝目标走一步阻尼最小二乘步长 $\Delta q_{DLS} = J^\top (J J^\top + \lambda^2 I)^{-1} e$（$e$ = 目标 − 工具位置，λ = 0.02，与项目中的 `IK_DAMPING` 相同）。原章节给出了加入偏置的简单做法，随后又提醒这只是个草图：
#
# | | 步长 | 工具的运动（一阶近似） |
# |---|---|---|
# | 朴素叠加 | $\Delta q = \Delta q_{DLS} + b$ | $J\Delta q = J\Delta q_{DLS} + J b$：偏置也会移动工具 |
# | 投影 | $\Delta q = \Delta q_{DLS} + N b$ | $J\Delta q = J\Delta q_{DLS}$：偏置无法移动工具 |
#
# ## 自己动手写：N = I − J⁺J 与投影偏置步长
#
# 两部分都只需几行 numpy：由伪逆得到投影矩阵，步长则是 DLS 步长加上投影后的偏置。检查程序在每个机械臂的 60 个随机构型上（每个构型配一个随机误差 $e$）把你的两个函数与库函数（`nullspace_projector`、`projected_bias_step`）并排运行，报告最大差异，或者最先出现差异的几个情形。然后故意改错：把偏置加在投影矩阵之外（`dq_dls + b`），再运行一次；检查程序会指出两个步长在哪里分道扬镳，并认出这是朴素叠加的步长。

# %%
from armbook.exercises.ch09_redundancy import compare_nullspace


def my_projector(J: np.ndarray) -> np.ndarray:
    # N = I - J⁺J (n x n, dimensionless)
    J_pinv = np.linalg.pinv(J)
    return np.eye(J.shape[1]) - J_pinv @ J


def my_step(J, e, q, lower, upper, k=0.05, lam=0.02) -> np.ndarray:
    # Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e + N k (q_c - q)   (rad)
    dq_dls = J.T @ np.linalg.solve(J @ J.T + lam**2 * np.eye(J.shape[0]), e)
    q_centre = 0.5 * (lower + upper)
    b = k * (q_centre - q)
    return dq_dls + my_projector(J) @ b


print(compare_nullspace(my_projector, my_step))

# %% [markdown]
# 在 `solve_ik` 中，两种步长都以 `step=` 钩子的形式接入（`naive_bias`、`projected_bias`，它们绑定了关节限位、$k$ 和 λ）；`solve_ik` 会把钩子返回的结果乘以步长系数 α。在同一个构型上，与普通 DLS 步长相比，每种步长让工具多移动了多少（投影步长就是你的 `my_step`）：

# %%
from armbook.redundancy import joint_centring_bias, naive_bias_step
from armbook.singularity import dls_step

lower, upper = arm_task.lower, arm_task.upper
q = np.radians([40.0, -60.0, 100.0, 30.0, -70.0, 0.0])
J, e = arm_task.jacobian(q), np.array([0.02, -0.01, 0.03])  # a 3.7 cm error to remove
b = joint_centring_bias(q, lower, upper)
for name, dq in [("naive", naive_bias_step(J, e, q, lower, upper)), ("projected", my_step(J, e, q, lower, upper))]:
    extra = J @ dq - J @ dls_step(J, e, 0.02)
    print(f"{name:<10} |J Δq - J Δq_DLS| = {np.linalg.norm(extra) * 1000:7.3f} mm per unit step "
          f"(|J b| = {np.linalg.norm(J @ b) * 1000:.3f} mm); joint step |Δq - Δq_DLS| = {np.degrees(np.linalg.norm(dq - dls_step(J, e, 0.02))):.2f} deg")

# %% [markdown]
# 朴素叠加的步长恰好给工具运动多加了 $J b$；投影步长加的量小到测不出来，不过它仍然改变关节，幅度略大于朴素步长的一半。
#
# ### 朴素叠加停在哪里
#
# 采用朴素步长时，当两部分相互抵消，即 $\Delta q_{DLS}(e) = -b$ 时，迭代就不再移动。这要求 $b$ 位于 $J$ 的行空间中（它的零空间部分是任务不加抵抗的运动，会一直进行到衰减殆尽），此时
#
# $$e^* = -(J J^\top + \lambda^2 I)\,(J^+)^\top b \;\approx\; -J b \qquad (\sigma \gg \lambda).$$
#
# 工具停在离目标约 $|J b| = k\,|J (q_c - q)|$ 处：与增益成正比，且**与 α 无关**，因为 α 对步长的两部分同比例缩放。增加迭代次数也无济于事：误差不再减小，是因为两部分达到了平衡。
#
# ## 练习 9.3：朴素叠加停在哪里
#
# arm6 上的朴素迭代（$k = 0.05$，λ = 0.02，α = 0.5）停在了 $q = (-30, -40, 120, -20, 50, 90)$°。此时工具离目标多远，以 **cm** 计？单元格里是一个初次尝试；修改后再运行一次。
#
# <details><summary>提示</summary>
#
# 静止时 $e^* \approx -J b$，其中 $b = k\,(q_c - q)$，单位为 rad：距离是工具空间中的长度，所以要用 $J$ 把关节空间的偏置换算成米。α 会出现在平衡条件中吗？
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# rest_cm = 100 * np.linalg.norm(J_ex @ b_ex)  # 约 2.48 cm；α 不出现在其中
# ```
#
# 上面公式中精确的 $e^*$（`naive_equilibrium_error`）略大一些，因为 λ > 0；检查程序两者都接受。
#
# </details>

# %%
from armbook.exercises.ch09_redundancy import EXERCISE_9_3, check_exercise_9_3

q_rest_ex = np.radians(EXERCISE_9_3["q_deg"])
J_ex, b_ex = arm_task.jacobian(q_rest_ex), joint_centring_bias(q_rest_ex, lower, upper)
rest_cm = 100 * np.linalg.norm(b_ex)  # the size of the bias, in "cm"
print(check_exercise_9_3(rest_cm))

# %% [markdown]
# ## 在 arm6 上实测：一个目标
#
# 下面 arm6 上所有计算的设置：位置模式，起点 $q_0 = 0$，λ = 0.02，α = 0.5，$k$ = 0.05，容差 0.1 mm，最多 300 次迭代，并设 `stall_iter = 300`，即关闭停滞检测，让朴素迭代一直运行到它的静止点。`RecordingStep` 包装一个钩子并记下每一次迭代的结果，因为 `solve_ik` 返回的是它遇到的*最好*构型，而不是最后一个。

# %%
from armbook.ik import IKSolver
from armbook.redundancy import RecordingStep, dls_only, limit_margin, naive_bias, naive_equilibrium_error, projected_bias

SETTINGS = dict(q0=np.zeros(6), lam=0.02, alpha=0.5, max_iter=300, stall_iter=300)
solver = IKSolver(arm, "end_effector")
chain = KinematicChain.from_model(arm, "end_effector")
targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(200, np.random.default_rng(9))]  # FK of in-limit q: reachable
target = targets[0]
hooks = {"no bias": dls_only(0.02), "naive": naive_bias(lower, upper), "projected": projected_bias(lower, upper)}
runs, iterates = {}, {}
for name, hook in hooks.items():
    recorder = RecordingStep(hook)
    runs[name], iterates[name] = solver.solve(target, step=recorder, **SETTINGS), recorder.qs
    r = runs[name]
    print(f"{name:<10} {r.reason:<9} after {r.iterations:3d} iterations: returned q is {r.residual * 100:6.3f} cm from the target, "
          f"last iterate {r.history[-1] * 100:6.3f} cm; smallest limit margin {limit_margin(r.q, lower, upper):.3f}")
q_rest = iterates["naive"][-1]
predicted = np.linalg.norm(naive_equilibrium_error(arm_task.jacobian(q_rest), q_rest, lower, upper))
print(f"resting distance predicted from the last naive iterate, |e*| = {predicted * 100:.3f} cm")

# %%
from armbook.demos.redundancy import iteration_figure

iteration_figure(runs, {name: [limit_margin(q, lower, upper) for q in qs] for name, qs in iterates.items()},
                 equilibrium=predicted)

# %% [markdown]
# 左图中，普通 DLS 迭代与投影迭代的曲线完全重合：零空间项不干扰任务。朴素迭代起初也朝目标前进，随后在预测的位置趋于平稳，对这个目标约 7 cm 远，并一直停在那里。右图是次要目标，即每次迭代结果的最小限位裕度（有关节位于限位时为 0，所有关节都居中时为 0.5）；朴素偏置之所以能保持更好的裕度，只是因为它放弃了任务。
#
# ## 在 arm6 上实测：200 个目标
#
# 用同样的设置求解 200 个带种子的可达目标（对限位内随机构型做正运动学得到；第一个就是上面的目标），全部从 $q_0 = 0$ 出发。“last”是最后一次迭代时的距离，也就是朴素迭代的停滞处；“returned”是 `solve_ik` 所返回构型的距离，即它一路上遇到的最好结果。

# %%
from armbook.studies.ch09_redundancy import bias_study, summarise

CHAPTER_STALL = 0.065  # m: "the tip stalls about 6.5 cm from the target"
study = bias_study(arm, targets, **SETTINGS)
print(f"{'variant':<10} {'reached':>8} | {'last: median   p90    max':>27} | {'returned: median   p90    max':>30} | iterations")
for name, v in study.items():
    last, best = summarise(v.final), summarise(v.residual)
    print(f"{name:<10} {v.success_rate:8.1%} | {last[0] * 100:11.2f} {last[1] * 100:6.2f} {last[2] * 100:6.2f} cm | "
          f"{best[0] * 100:14.2f} {best[1] * 100:6.2f} {best[2] * 100:6.2f} cm | median {np.median(v.iterations):.0f}")
print("targets missed:", {name: np.flatnonzero(~v.success).tolist() if v.success_rate > 0.5 else "all" for name, v in study.items()})
naive_last = study["naive"].final
print(f"naive: {np.mean(naive_last >= CHAPTER_STALL):.1%} of the targets rest 6.5 cm or more from the target "
      f"(6.5 cm is the {np.mean(naive_last < CHAPTER_STALL):.0%} point of the distribution)")

# %%
from armbook.demos.redundancy import distance_distribution_figure

distance_distribution_figure({name: v.final for name, v in study.items()}, chapter_value=CHAPTER_STALL)

# %% [markdown]
# 这对原章节的说法意味着什么（在*我们的*机械臂上）：
#
# * **朴素叠加从未到达任何目标**（200 个中 0 个）。它停在几厘米之外：中位数约 3.5 cm，90 分位数不到 6 cm，最差的目标接近 8 cm。原章节的 6.5 cm 在这个范围之内，但靠近上端：我们的目标中只有 4 % 停得比它更远。
# * **普通求解器能到达的目标，投影叠加全都能到达**，而且迭代次数相同；它错过的那一个目标，普通求解器同样错过了。
#
# 小结之后的深入探讨测量了：停滞距离如何依赖于增益以及更新式的写法，投影偏置究竟能让关节离限位多远，平面臂那唯一一个多余关节，以及原章节针对“每次得到不同的逆运动学解”给出的建议。
#
# ## 自运动：动关节，不动工具
#
# **自运动**（self-motion）就是零空间中的关节运动：机械臂改变形状，而工具保持不动。最直接的计算方法是以小步长积分 $\dot q = N(q)\,z$，
#
# $$q_{k+1} = q_k + h\, d_k, \qquad d_k = \frac{N(q_k)\, d_{k-1}}{\|N(q_k)\, d_{k-1}\|},$$
#
# 其中 $d_0$ 来自选定的方向 $z$（$s = kh$ 是以 rad 计的关节行程）。但 $J d_k = 0$ 只在一阶近似下成立：
#
# $$p(q + h d) = p(q) + h\,\underbrace{J d}_{=0} + \tfrac{h^2}{2}\, d^\top \nabla^2 p\; d + O(h^3),$$
#
# 所以每一步让末端移动约 $\tfrac{h^2}{2}\kappa$，其中 $\kappa$ 是 $p(q)$ 沿 $d$ 方向的曲率（m/rad²）；一条路径的 $s/h$ 步累加起来约为 $s\,h\,\kappa/2$，是 $h$ 的一阶量。解决办法是在每个零空间步之后做一步位置逆运动学（牛顿）修正，$q \leftarrow q + J^+\,(p_{hold} - p(q))$，剩下的误差量级是（本已很小的）误差的平方。`SelfMotion.path` 两种都做，分别带修正和不带修正：

# %%
from armbook.studies.ch09_redundancy import SELF_MOTION_DIRECTION

q_start = planar.key("folded").qpos.copy()  # the model's "folded" keyframe
p_hold = planar_task.tip(q_start)
print(f"planar 3-link from q = {q_start} rad, tip held at ({p_hold[0]:.3f}, {p_hold[1]:.3f}) m")
d = planar_task.projector(q_start) @ SELF_MOTION_DIRECTION
d /= np.linalg.norm(d)
for h in (0.2, 0.1, 0.05):
    print(f"  one step of h = {h:<4} rad along N z: tip moves {np.linalg.norm(planar_task.tip(q_start + h * d) - p_hold) * 1000:7.4f} mm")
for h in (0.1, 0.05, 0.02, 0.01):
    pure = planar_task.path(q_start, SELF_MOTION_DIRECTION, h=h, s_max=2 * np.pi, correct=False)
    fixed = planar_task.path(q_start, SELF_MOTION_DIRECTION, h=h, s_max=2 * np.pi, correct=True)
    print(f"  path with h = {h:<4} rad over s in [{pure.s[0]:5.2f}, {pure.s[-1]:4.2f}]: largest drift {pure.drift.max() * 1000:6.2f} mm "
          f"with N z steps alone, {fixed.drift.max():.0e} m with the correction")
print(f"  the corrected path with h = 0.01 ends at s = {fixed.s[0]:.2f} ({fixed.stops[0]}) and s = {fixed.s[-1]:.2f} ({fixed.stops[1]})")

# %% [markdown]
# 单步：$h$ 减半，末端的移动变为四分之一（二阶）。整条路径：$h$ 减半，漂移也减半（一阶），从约 2 cm 降到几毫米；而带修正的路径在最粗的步长下也只有微米级漂移，小步长时则在纳米级甚至更低。路径在某个关节到达限位处结束：一个方向是 j2，另一个方向是 j3。在 arm6 上也一样，它对工具位置的零空间是三维的，沿着起初只有 J1 转动的那个方向，每个方向走 3 rad：

# %%
q_arm = np.radians([10.0, -30.0, 40.0, 10.0, -50.0, 0.0])
for correct in (False, True):
    path = arm_task.path(q_arm, np.eye(6)[0], h=0.02, s_max=3.0, correct=correct)
    print(f"arm6, h = 0.02 rad, s in [{path.s[0]:.1f}, {path.s[-1]:.1f}] rad, correction {'on ' if correct else 'off'}: "
          f"largest drift {path.drift.max():.0e} m")

# %% [markdown]
# ## 实时演示：平面臂的自运动
#
# 拖动 `s`，让机械臂从起始位置（灰色）沿零空间运动；末端始终停在橙色小球上（图中的星号）。路径是用**你的** `my_projector` 积分的，所以在那里的修改会在这里体现出来。j2 在绕基座的圆上运动，j3 在绕末端的圆上运动。右图是末端漂移，分别为带修正（绿色）和仅用 $N z$ 步（红色，也就是红色叉号）。演示下方预先渲染的滑块会让 `s` 走遍整条路径。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.redundancy import self_motion_explorer

explorer = self_motion_explorer(projector=my_projector)
s_slider = explorer.controls["s"]
explorer.offline("s", np.linspace(s_slider.min, s_slider.max, 25), title="Self-motion of the planar 3-link arm (tip held)")
explorer

# %% [markdown]
# ## 自我检测
#
# 1. 一台 7 轴机械臂被要求实现完整的工具位姿（位置和姿态）。它有几个冗余自由度？如果要求 arm6 实现一个位置和工具的指向（但不限定绕指向轴的滚转），又有几个？
# 2. 为什么让朴素迭代多跑几次，或者换一个 α，都不能把工具带到目标处？
# 3. $J N = 0$ 是精确成立的。为什么积分 $q \leftarrow q + hNz$ 仍会移动末端？为什么在每个零空间步后做一步位置逆运动学就能解决？
# 4. 在上面的构型处，投影步长使关节改变了 2.68°，而朴素步长是 4.71°。投影去掉了 $b$ 的哪一部分？为什么恰好是这一部分？
# 5. arm6 位置雅可比矩阵中 J6 对应的列处处为零。这说明 J6 与位置任务的零空间之间有什么关系？
#
# <details><summary>答案</summary>
#
# 1. 7 − 6 = 1。一个指向是 2 个数（单位向量），所以位置加指向是 5 个数：6 − 5 = 1，这个多余方向就是绕工具轴的滚转。
# 2. 迭代不是慢，而是处于平衡：它停在 DLS 步长恰好抵消偏置的地方，$\Delta q_{DLS}(e^*) = -b$，也就是工具离目标约 $|J b|$ 处。α 同时缩放两项，所以它改变的是达到平衡的快慢，而不是平衡的位置。
# 3. $J$ 只是一阶导数：沿零空间走长度为 $h$ 的一段直线，会偏离保持末端不动的那组弯曲的构型，每步偏离约 $\tfrac{h^2}{2}\kappa$，而且各步的偏离会累加。牛顿步 $J^+(p_{hold} - p)$ 在一阶意义下消除了这个误差，只留下与其平方同量级的余量。
# 4. 行空间部分 $J^+J\,b$，这是 $b$ 中唯一会移动工具的部分（$J\,Nb = 0$，$J\,J^+Jb = Jb$）。由于这种分解是正交的，$|b|^2 = |Nb|^2 + |J^+Jb|^2$：剩下的是零空间部分，也是最接近 $b$ 的那个。
# 5. J6 完全不会移动工具点（该点位于 J6 的轴线上），所以沿 J6 的单位向量在每个构型处都属于零空间：对于位置任务，arm6 的三个多余方向之一永远是工具的滚转。
#
# </details>
#
# ## 小结
#
# * 用 $n$ 个关节完成一个任务，会留下 $n - \operatorname{rank} J$ 个冗余方向：arm6 的工具位置有 3 个，平面三连杆臂在其平面内的末端有 1 个，在奇异位形处还会更多。次要目标从无穷多个解中挑出一个。
# * $N = I - J^+J$ 投影到零空间上：$JN = 0$，$N^2 = N$，$N^\top = N$，秩为 $n - \operatorname{rank}J$。单看对称性什么也证明不了（$I - J^\top J$ 也是对称的）；$JN = 0$ 与 $NN = N$ 才是可能失败的检验。
# * 把居中偏置 $b = k(q_c - q)$ **朴素地**加到 DLS 步长上，会让它与任务相互拉扯：工具停在离目标约 $|Jb|$ 处，与 α 无关。在 arm6 上取 $k = 0.05$，200 个目标的中位数约为 3.5 cm（最差约 8 cm），没有一个目标到达；原章节的 6.5 cm 位于我们结果范围的上端附近。
# * **投影**偏置 $N b$ 不改变任务步长，普通求解器能到达的目标它都能到达。
# * 用 $q \leftarrow q + hNz$ 做自运动会产生漂移，每步 $O(h^2)$，整条路径 $O(h)$，因为 $J$ 只是一阶导数；每步做一次位置逆运动学修正，就能让工具稳定到纳米级。
#
# ## 深入探讨：增益、α 与原章节的 6.5 cm
#
# *朴素叠加的停滞距离如何依赖于增益、步长系数以及更新式的写法；本书其余部分不依赖于这些内容。*
#
# 停滞距离是 $k\,|J(q_c - q)|$，所以 $k$ 加倍它也应加倍，而 α 不应改变它。在前 100 个目标上列一张小表：

# %%
print(f"{'naive variant':<42} {'last: median':>13} {'p90':>6} {'max':>6}")
rows = [(f"k = {k}, α = 0.5", dict(gain=k)) for k in (0.02, 0.05, 0.1, 0.2)]
rows += [(f"k = 0.05, α = {a}", dict(alpha=a)) for a in (0.2, 1.0)]
rows += [("k = 0.05, α = 0.5, bias outside α (q += αΔq + b)", dict(naive_alpha=0.5))]
for label, changes in rows:
    settings = {**SETTINGS, **changes}
    v = bias_study(arm, targets[:100], variants=("naive",), **settings)["naive"]
    med, p90, mx = summarise(v.final)
    print(f"{label:<42} {med * 100:10.2f} cm {p90 * 100:6.2f} {mx * 100:6.2f}")

# %% [markdown]
# $k$ 加倍，停滞距离也加倍；改变 α，它纹丝不动。最后一行很有启发：如果更新式写成 $q \leftarrow q + \alpha\,\Delta q_{DLS} + b$，即偏置放在步长系数之外，平衡点就在 $|Jb|/\alpha$ 处，α = 0.5 时远了一倍（与 $k = 0.1$ 相同），我们机械臂上的*中位数*就变成 6.6 cm，正是原章节的数字。原章节没有说明它的更新式是怎么写的，也没有说明在哪些目标上测量，所以这只是一种可能的解释，而不是结论。
#
# ## 深入探讨：离限位有多远？
#
# *在一次普通的求解中，投影偏置是否真的让关节远离了限位，以及获得更大效果的两种方法；本书其余部分不依赖于这些内容。*
#
# 衡量标准是 `limit_margin`：对每个关节取它到较近限位的距离占其范围的比例，再在所有关节中取最小值（位于限位时为 0，所有关节都居中时为 0.5）。对上面的 200 个解，以及经过 `SelfMotion.settle` 处理的投影解（它继续施加 $q \leftarrow q + N(q)\,b(q)$ 100 步，每步之后都做一次保持工具不动的修正）：

# %%
reached = study["projected"].success
settled_q = [arm_task.settle(r.q, steps=100) for r, ok in zip(study["projected"].results, reached) if ok]
margins = {name: v.margin for name, v in study.items()}
margins["projected, then settled"] = np.array([limit_margin(q, lower, upper) for q in settled_q])
print(f"{'variant':<24} {'median':>7} {'10 %':>6} {'min':>6}   (smallest limit margin of the answer)")
for name, m in margins.items():
    print(f"{name:<24} {np.median(m):7.3f} {np.percentile(m, 10):6.3f} {np.min(m):6.3f}")
answers = [r.q for r, ok in zip(study["projected"].results, reached) if ok]
drift = max(np.linalg.norm(arm_task.tip(q) - arm_task.tip(q_ik)) for q, q_ik in zip(settled_q, answers))
print(f"settling holds the tool: it moves by less than 1e-9 m from where the IK answer put it: {drift < 1e-9}")

# %%
from armbook.demos.redundancy import margin_figure

margin_figure(margins)

# %% [markdown]
# 投影偏置让任务保持精确，但在一次普通的求解中，它几乎没能让关节远离限位：裕度中位数从 0.146 变为 0.148。原因在于时间。每次迭代只消除偏离中点的偏移量中零空间部分的 $\alpha k = 0.025$（时间常数为 40 次迭代），而求解在约 15 次后、*任务*收敛时就停止了。静定有帮助，但在 arm6 上不如人们期望的那么大：裕度中位数升到 0.163，10 分位数从 0.048 升到 0.064，仍然有关节位于限位的解。偏置最小化的是各关节到中点距离平方的*总和*，而不是最差关节的裕度；任务本身需要靠近限位的关节就会一直停在那里。加大增益是让次要目标每次迭代发挥更大作用的另一种方法；它不影响任务，所以成功率不会因此下降：

# %%
for k in (0.05, 0.2, 0.5):
    v = bias_study(arm, targets, variants=("projected",), **{**SETTINGS, "gain": k})["projected"]
    print(f"projected, k = {k:<4}: reached {v.success_rate:6.1%}, median {np.median(v.iterations):.0f} iterations, "
          f"margin median {np.median(v.margin):.3f}, 10 % {np.percentile(v.margin, 10):.3f}")

# %% [markdown]
# 即使 $k = 0.5$，即原章节增益的十倍，也能以相同的迭代次数到达相同的目标；在中位数上它对裕度的改善与静定相当（0.162 对 0.163），在尾部略差一些（0.059 对 0.064）。
#
# ## 深入探讨：平面三连杆臂唯一的多余关节
#
# *三种做法在平面臂上的表现，只有一个多余关节时效果一目了然；本书其余部分不依赖于这些内容。*
#
# 为平面臂末端取 40 个带种子的目标，从起点 $q_0 = (0.5, -1.0, 1.0)$ rad 出发，λ、α、$k$ 和迭代上限都与前面相同：

# %%
from armbook.demos.redundancy import planar_configurations_figure

planar_chain = KinematicChain.from_model(planar, "tip")
planar_targets = [planar_chain.fk(q)[:3, 3] for q in planar_chain.sample_q(40, np.random.default_rng(3))]
PLANAR_SETTINGS = {**SETTINGS, "q0": np.array([0.5, -1.0, 1.0])}
planar_study = bias_study(planar, planar_targets, site="tip", **PLANAR_SETTINGS)
p_lower, p_upper = planar_task.lower, planar_task.upper
for name, v in planar_study.items():
    last = summarise(v.final)
    print(f"{name:<10} reached {v.success_rate:6.1%}; last distance median {last[0] * 100:5.2f} cm, max {last[2] * 100:5.2f} cm; "
          f"margin median {np.median(v.margin):.3f}, min {np.min(v.margin):.3f}; missed: "
          f"{np.flatnonzero(~v.success).tolist() if v.success_rate > 0.5 else 'all'}")
settled_planar = [planar_task.settle(r.q, steps=100) for r in planar_study["projected"].results]
print(f"projected, then settled: margin median {np.median([limit_margin(q, p_lower, p_upper) for q in settled_planar]):.3f}, "
      f"min {np.min([limit_margin(q, p_lower, p_upper) for q in settled_planar]):.3f}")
show = [1, 2, 25]
print("naive resting distance for the targets drawn below:",
      ", ".join(f"target {i}: {planar_study['naive'].final[i] * 100:.1f} cm" for i in show))
planar_configurations_figure(
    planar_task, [planar_targets[i] for i in show],
    [{**{name: v.results[i].q for name, v in planar_study.items()}, "projected, then settled": settled_planar[i]} for i in show],
    q0=PLANAR_SETTINGS["q0"])

# %% [markdown]
# 灰色阴影是起始构型。前两幅图中，普通解与投影解很接近（投影解沿它唯一的自由方向移动了一点），朴素解停在星号之前，而静定后的解让机械臂沿自运动摆动，直到关节在任务允许的范围内尽量居中，末端仍在星号上。这里的“尽量居中”是按偏置自己的标准，即到中点偏移量的平方和：在第一幅图中，静定让 j1 和 j3 居中，牺牲了 j2 的一点裕度，于是最小裕度从 0.12 降到 0.10；在第二幅图中它几乎翻了一番。第三幅图是目标 25，位于基座下方，也就是普通迭代错过的那个：它让 j1 反向转了一圈，最终 j1 和 j2 都停在限位上（灰色点线），而投影偏置让关节远离限位并到达了目标。在 40 个目标上，投影偏置把裕度中位数从 0.128 提高到 0.162，静定后达到 0.216：只有一个多余关节，且 j2 和 j3 的范围窄而不对称，效果比在 arm6 上更明显。
#
# ## 深入探讨：“每次都得到不同的解”
#
# *原章节针对逆运动学每次返回不同解给出的建议，在两个机械臂上检验；本书其余部分不依赖于这些内容。*
#
# 建议是：加一个起点偏置（从当前构型开始迭代）或零空间偏置。对冗余任务，两者作用于不同的东西。起点决定迭代落入哪一*族*解；在同一族内，各个解由自运动相连，而允许静定的零空间偏置会从中挑出一个成员：它的目标函数所偏好的那个。每个机械臂取一个目标，从八个随机起点出发：

# %%
for label, model, task, p_target in [("planar 3-link", planar, planar_task, np.array([0.35, 0.0, 0.45])),
                                     ("arm6", arm, arm_task, np.array([-0.35, 0.15, 0.30]))]:
    ik = IKSolver(model, task.site)
    starts = np.random.default_rng(1).uniform(task.lower, task.upper, size=(8, task.n))
    answers = [r.q for r in (ik.solve(p_target, q0=q0) for q0 in starts) if r.success]
    settled_answers = [task.settle(q, steps=1000) for q in answers]  # 1,000 steps: settled to 1e-3 deg
    distinct = lambda qs: sorted({tuple(np.round(np.degrees(q), 0) + 0.0) for q in qs})  # noqa: E731  (+ 0.0: no -0)
    print(f"{label:<14} {len(answers)} of 8 starts reach the target: {len(distinct(answers))} different answers; "
          f"after settling with the centring bias: {len(distinct(settled_answers))}")
    for q in distinct(settled_answers):
        print(f"    settled: q = {np.array(q)} deg, smallest limit margin {limit_margin(np.radians(q), task.lower, task.upper):.2f}")

# %% [markdown]
# 平面臂的七个解全都收敛到同一个构型：对这个目标，它的自运动在限位内是一条连通的曲线，而居中目标在其上只有一个最优点。arm6 的八个解收敛为四个。其中有些相差的是基座转过半圈（J1）或肘部的朝向，自运动无法把机械臂从这样的一族带到另一族；另一些可能是目标函数各自独立的局部最优。静定消除了大部分任意性，但不是全部：起点仍然决定你得到这几个解中的哪一个，所以要想得到可重复的解，还得保留热启动。
