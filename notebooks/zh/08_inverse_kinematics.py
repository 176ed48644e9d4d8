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
# [English](../08_inverse_kinematics.ipynb) · **中文**

# %% [markdown]
# # 8 · 逆运动学
#
# **学习目标。** 学完本章，你能够
#
# 1. 说明为什么从工具位姿反推关节值（逆运动学，inverse kinematics，IK）可能无解、有一个解或有多个解，并能区分如实报告的失败和错误的答案；
# 2. 写出用阻尼最小二乘的雅可比迭代法，并选择它的 α 和 λ；
# 3. 在球面腕处把 6 轴机械臂解析地求解出来，并从它的多个解中选出一个。
#
# 正运动学（FK）恰好有一个答案。逆运动学问的是“哪些关节值能把工具放到*这里*？”，这份省心就没有了：
#
# | 性质 | 含义 | 应对办法 |
# |---|---|---|
# | 可能**没有**答案 | 目标在工作空间之外，或者需要某个关节超出其限位 | 检测出来并如实说明 |
# | 可能有**多个**答案 | 肘部向上或向下、肩部朝前或朝后、腕部翻转或不翻转 | 有意识地选择一个 |
# | 6 轴机械臂每个位姿**最多有 8 个**解 | 上述选择的 2 x 2 x 2 种组合 | 一种选解策略 |
# | 只有部分机械臂存在**解析解** | 方程对 q 是非线性的 | 迭代求解，或者把机械臂设计成有解析解 |
# | **奇异**位姿 | 雅可比矩阵丢失一个方向 | 对步长加阻尼（第 7 章） |
#
# 一般的串联链没有解析解，只能迭代求解；但大多数工业 6 轴机械臂在*设计*时就保证了解析解的存在：它们最后三个轴交于一点（球面腕）。本书的机械臂也是如此，本章把两种求解器都写出来：适用于任何机械臂的迭代求解器，以及适用于这一类机械臂的解析求解器。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import numpy as np

# Built on armbook.ik, armbook.ik_analytic, armbook.ik_choice (this chapter's concept modules)
from armbook.fk import KinematicChain
from armbook.ik import IKSolver, solve_ik
from armbook.ik_analytic import SphericalWristIK
from armbook.ik_choice import select_solution
from armbook.models import load

model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
q_goal = np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0])
T_goal = chain.fk(q_goal)  # a pose we know to be reachable: FK of an in-limit q
print("target position p =", np.round(T_goal[:3, 3], 4), "m")

# %% [markdown]
# ## 雅可比迭代法
#
# 雅可比矩阵（第 6 章）给出小步长下的 $\Delta x \approx J(q)\,\Delta q$，反过来用，它告诉我们哪一步关节运动能消除一个小误差。误差较大时，求解器只走这一步的一部分，重新观察，再重复：
#
# 1. FK：工具现在在哪里，$p(q)$？
# 2. 误差：$e = p_{target} - p(q)$（m）；若 $\|e\| <$ `tol`：结束；
# 3. 在当前 $q$ 处计算雅可比矩阵 $J(q)$（MuJoCo 的 `mj_jacSite`）；
# 4. 阻尼最小二乘步 $\Delta q = J^\top (J J^\top + \lambda^2 I)^{-1} e$（第 7 章）；
# 5. $q \leftarrow \mathrm{clip}(q + \alpha\,\Delta q,\ q_{min},\ q_{max})$，如果有关节的移动会超过 `max_step` = 0.5 rad，先把 $\alpha\,\Delta q$ 缩短；回到第 1 步。
#
# 在 `mode="pose"` 中，误差还包含**姿态误差**，即还差的旋转 $R_{target} R(q)^\top$，表示为转轴乘以转角（rad），$J$ 也加上它的转动行。是否成功由返回的 $q$ 的 FK 来判定；如果求解不再有进展（`stall_iter` 次迭代），就会停止并给出原因。

# %%
result = solve_ik(model, None, T_goal[:3, 3], q0=np.zeros(6))
print(result)
print("error at each iteration (mm):", ", ".join(f"{e * 1000:.3g}" for e in result.history))
print(f"FK of the returned q misses the target by {np.linalg.norm(chain.fk(result.q)[:3, 3] - T_goal[:3, 3]) * 1000:.4f} mm")
print("returned q (deg):", np.round(np.degrees(result.q), 1))
print("q_goal     (deg):", np.round(np.degrees(q_goal), 1))

# %% [markdown]
# α = 0.5 时，每一步大约消除一半的误差。求解器为这个目标找到了*一个* $q$，但不是 `q_goal`：只要求位置时，机械臂还多出三个关节的自由。给定完整位姿后，解就被限定为少数几个中的一个（这里正是我们一开始用来生成目标的那个）：

# %%
pose_result = solve_ik(model, None, T_goal, mode="pose", q0=np.zeros(6))
print(pose_result)
print("returned q (deg):", np.round(np.degrees(pose_result.q), 1))

# %% [markdown]
# ## 自己动手写：DLS 逆运动学循环
#
# 下面把 `IKSolver` 的位置模式循环完整写出，并采用库中对限位的处理方式：顶在限位上的关节不分担这一步（把 $J$ 中它的那一列置零，重新求解这一步），而 J4 和 J6 的范围超过一整圈，会绕 $2\pi$ 回绕。`compare_ik_loop` 在 60 个可达目标上从相同的起点分别运行它和 `IKSolver.solve`。这个单元格是正确的；把它改坏（去掉阻尼、设置 `alpha=1.0`，或删掉限位处理那一段），再运行一次，看看差别出在哪里。

# %%
from armbook.exercises.ch08_inverse_kinematics import compare_ik_loop

solver = IKSolver(model, "end_effector")
lower, upper = solver.lower, solver.upper  # the joint limits (rad)
wraps = solver.wraps                       # True for J4 and J6, whose ranges span a full turn or more


def my_ik(arm, p_target, q0, alpha=0.5, lam=0.02, tol=1e-4, max_iter=200, max_step=0.5):
    """Position IK by DLS iteration; returns (q in rad, converged, iterations)."""
    def dls(J, e):                                          # Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e
        return J.T @ np.linalg.solve(J @ J.T + lam**2 * np.eye(len(e)), e)
    q = np.array(q0, dtype=float)
    for k in range(max_iter + 1):
        arm.update(q)                                       # 1. FK at the current q
        error = p_target - arm.site_position()              # 2. what is still missing (m)
        if np.linalg.norm(error) < tol:
            return q, True, k
        if k == max_iter:
            return q, False, k
        J_pos = arm.site_jacobian()[0]                      # 3. the 3 x 6 position Jacobian
        dq = dls(J_pos, error)                              # 4. the DLS step
        for _ in range(2):                                  #    joints pressed against a limit get no share
            held = ~wraps & (((q <= lower) & (dq < 0)) | ((q >= upper) & (dq > 0)))
            if not held.any():
                break
            J_pos[:, held] = 0.0
            dq = dls(J_pos, error)
            dq[held] = 0.0
        dq = alpha * dq
        dq *= min(1.0, max_step / np.abs(dq).max())         # 5. no joint moves more than max_step
        q = q + dq
        q[wraps & (q > upper)] -= 2 * np.pi                 #    J4 and J6 wrap by a full turn,
        q[wraps & (q < lower)] += 2 * np.pi
        q = np.clip(q, lower, upper)                        #    the other joints stop at their limits


print(compare_ik_loop(my_ik))

# %% [markdown]
# ## 步长 α 与阻尼系数 λ
#
# 每次只改变一个设置，都从同一个起点出发。左图：α，用上面的目标。右图：λ，用一个靠近工作空间边缘的目标，那里的雅可比矩阵几乎奇异。

# %%
from armbook.demos.ik import convergence_figure

analytic = SphericalWristIK(model, "end_effector")
q_stretched = np.array([0.3, -1.0, -analytic.phi + 0.05, 0.0, 0.1, 0.0])  # elbow 0.05 rad short of straight
p_edge = chain.fk(q_stretched)[:3, 3]
print(f"edge target: {solver.reach.distance(p_edge):.4f} m from the shoulder "
      f"(the reach from there is at most {solver.reach.radius:.4f} m)")
by_alpha = {f"α = {a}": solver.solve(T_goal[:3, 3], q0=np.zeros(6), alpha=a) for a in (0.1, 0.3, 0.5, 0.8, 1.0)}
by_lam = {f"λ = {lam}": solver.solve(p_edge, q0=np.zeros(6), lam=lam) for lam in (0.005, 0.02, 0.1, 0.3)}
for label, r in {**by_alpha, **by_lam}.items():
    print(f"{label:<10} {r.reason:<9} after {r.iterations:3d} iterations, error {r.residual * 1000:8.4f} mm")
convergence_figure({"step size α (λ = 0.02)": by_alpha, "damping λ (α = 0.5), target near the edge": by_lam}, tol=1e-4)

# %% [markdown]
# * **α** 决定收敛速率：每一步大约消除误差的 α 倍。建议取 α = 0.1 到 0.6 是针对难办的情况，这时大步长会冲过头；`max_step` 能挡住其中的大多数（见后文的深入探讨）。
# * **λ** 在雅可比矩阵很小的地方牺牲速度：DLS 把奇异值为 σ 的方向按 σ / (σ² + λ²) 缩放，而不是 1/σ。在边缘附近，朝外方向的 σ 很小，所以大的 λ 会爬得很慢；小的 λ 则会在恰好奇异的位形附近让步长变大（第 7 章）。λ = 0.02 是一个折中。
#
# ## 无解的时候
#
# 肩部正前方 0.9 m 处的目标超出了可达范围。求解器既不抛出异常，也不假装成功：它返回自己最好的尝试、`success=False`，以及一句说明原因的话：

# %%
shoulder = solver.reach.p_world
far = solver.solve(shoulder + np.array([-0.9, 0.0, 0.0]), q0=np.zeros(6))
print("success:", far.success, "| reason:", far.reason, "| iterations:", far.iterations)
print(far.message)
print("q within the limits:", bool(np.all((far.q >= chain.lower) & (far.q <= chain.upper))),
      "| finite:", bool(np.all(np.isfinite(far.q))))
print(f"the shoulder (J2 axis) is at {shoulder} m; the reach from it is {solver.reach.radius:.4f} m = "
      + " + ".join(f"{length:.4f}" for length in solver.reach.lengths) + " m")

# %% [markdown]
# “超出可达范围”是一个证明：目标到肩部（J2 轴，无论 J1 怎样转动它都不动）的距离超过了上臂 + 前臂 + 工具的长度。在这个界限以内，求解器只能说出它看到了什么。下面这个目标作为位置是可达的，但要求工具笔直地指回机器人；只求位置能成功，求完整位姿则会停滞：

# %%
from armbook.frames import make_transform
from armbook.so3 import rot_z

T_back = make_transform(rot_z(np.pi), [-0.45, 0.0, 0.35])  # TCP frame turned half a turn: the tool points along +X
print("position only:", solver.solve(T_back[:3, 3], q0=np.zeros(6)))
print("full pose:    ", solver.solve(T_back, q0=np.zeros(6), mode="pose"))

# %% [markdown]
# 这条消息无法证明这个位姿不可能达到，它也如实这么说；下面的解析解可以证明。（第 10 章重现了常见的 IK 失败；有一节深入探讨把原书章节的故障排查表对应到这个求解器上。）
#
# ## 练习 8.1：可达界限能证明什么
#
# 对下面五个目标（世界坐标系，m）中的每一个，可达界限能否*证明* arm6 没有任何构型能到达那里？利用上面第二个单元格打印出的肩部位置和可达距离，用五个布尔值回答（`True`：已证明不可达）。单元格里是一个典型的初次尝试；修改它，再运行一次。
#
# <details><summary>提示</summary>
#
# 这个界限是以肩部（J2 轴）为中心的球，而不是以底座为中心：J1 让机械臂绕一根穿过肩部的竖直轴转动，所以这个点永远不动。球的半径是从那里起整条链的长度：上臂、前臂*以及*工具。球内的目标并没有被证明可达；界限对它什么也没说。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# my_answer = [bool(solver.reach.distance(p) > solver.reach.radius) for p in EXERCISE_8_1["targets"]]
# ```
#
# 得到 `[True, False, True, False, False]`：第一个和第三个目标离位于 (0, 0, 0.32) m 的肩部超过 0.6566 m。第二个目标离*底座*超过这个距离，第二个和第四个目标离肩部的距离超过上臂加前臂（$a + b$），但两者都在界限以内。
#
# </details>

# %%
from armbook.exercises.ch08_inverse_kinematics import EXERCISE_8_1, check_exercise_8_1

print("targets (m):", EXERCISE_8_1["targets"])
my_answer = [bool(np.linalg.norm(p) > 0.6566) for p in EXERCISE_8_1["targets"]]
print(check_exercise_8_1(my_answer))

# %% [markdown]
# ## 交互演示：机械臂跟随目标
#
# 用滑块移动目标。每次移动都以当前构型为热启动运行 `solve_ik`，所以机械臂运动平滑。到达目标时球为绿色，未到达时为红色；右侧的图显示这次求解的收敛过程。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.ik import follow_target

follower = follow_target(start=(-0.35, 0.15, 0.30))
follower.offline("x", np.linspace(-0.72, -0.06, 23), title="Move the target along x (y = 0.15 m, z = 0.30 m)",
                 hold={"y": 0.15, "z": 0.30})
follower

# %% [markdown]
# ## arm6 的解析解：位置与姿态分开求
#
# arm6 的 J4、J5 和 J6 三个轴交于一点，即**腕部中心**（wrist centre；球面腕，第 1 章）。腕部关节让工具*绕*这个点转动，却从不移动这个点，因此问题分成两部分（Pieper 方法）：
#
# **1. 腕部中心必须在哪里？** 工具中心点（TCP）沿工具的接近轴 $\hat a$ 距它 $d_6$：$p_{wc} = p_{tcp} - d_6\,\hat a$。arm6 的工具沿它**自身的 −x 轴**接近，$\hat a = -R_{world,tcp}\,(1, 0, 0)^\top$（许多机器人用的是 +z）。
#
# **2. 由 J1、J2、J3 把腕部中心放到那里。** 设腕部中心在 J1 坐标系中位于 $(x, y, z)$，J1 把机械臂所在的竖直平面转向它，$q_1 = \operatorname{atan2}(-y, -x)$（“front”：机械臂的正面是连杆 1 的 −x 方向），或者再转半圈，向后仰（“back”）。从位于 $(s_x, 0, s_z)$ 的肩部看，腕部中心在该平面内位于 $u = x\cos q_1 + y \sin q_1 - s_x$，$w = z - s_z$：这是一个边长为 $a$（上臂）和 $b$（前臂）的三角形。前臂是弯的：在 J3 坐标系中，腕部中心距肘部 $(-0.28, 0, 0.03)$ m，所以 $b = \sqrt{0.28^2 + 0.03^2}$，三角形在肘部的角为 $\theta_2 = q_3 + \varphi$，其中 $\varphi = \operatorname{atan2}(-0.28, 0.03)$。由余弦定理，令 $r^2 = u^2 + w^2$，可得两种解（肘部向上、肘部向下）：
#
# $$\cos\theta_2 = \frac{r^2 - a^2 - b^2}{2ab}, \qquad
#   q_2 = \operatorname{atan2}(u, w) - \operatorname{atan2}(b\sin\theta_2,\ a + b\cos\theta_2), \qquad
#   q_3 = \theta_2 - \varphi .$$
#
# **3. 由 J4、J5、J6 补足姿态。** $R_{world,3}$ 已知后，剩下的部分由腕部提供：$R_x(q_4)\,R_y(q_5)\,R_x(q_6) = R_{world,3}^\top R_{world,flange}$。其 $(0,0)$ 元素为 $\cos q_5$，所以 $q_5 = \pm\arccos(\cdot)$（$q_5 < 0$ 时腕部为 “no flip”，$q_5 > 0$ 时为 “flip”：这是本书的命名），随后可求出 $q_4, q_6$。两个腕部解互为伙伴：$(q_4 + \pi, -q_5, q_6 + \pi)$。
#
# 2 x 2 x 2 = 8 个候选解。每个长度和偏移都从模型文件中读取：

# %%
print(f"shoulder (J2 axis) in the J1 frame: {analytic.p_j1_shoulder} m; J1 frame origin in the world: {analytic.T_world_j1[:3, 3]} m")
print(f"a (J2 to J3) = {analytic.a:.4f} m;  b (J3 to wrist centre) = {analytic.b:.4f} m;  φ = {np.degrees(analytic.phi):.2f} deg")
print(f"TCP in the flange frame: {analytic.p_flange_tcp} m  (d6 = {np.linalg.norm(analytic.p_flange_tcp):.3f} m along the tool axis, -X of link6)")
goal = analytic.solve(T_goal)
print(goal)
print(f"largest FK error over all solutions: {max(s.fk_error for s in goal.solutions):.1e}")
print("q_goal is solution", [k for k, s in enumerate(goal.solutions) if np.abs(s.q - q_goal).max() < 1e-9])

# %% [markdown]
# 每个候选解经 FK 都能复现目标。在可能的情况下，角度会加减 2π 移到关节范围内；仍然超出限位的解会被标记出来，而不是丢掉。
#
# ## 自己动手写：腕部中心与三角形
#
# 把第 1 步和第 2 步写成代码：`my_wrist_centre`（由 TCP 位姿求 $p_{wc}$）和 `my_arm_angles`（由 J1 坐标系中的腕部中心求四个分支的 $(q_1, q_2, q_3)$：front、back，每个各取 $\theta_2 = \pm\arccos$），在 200 个随机位姿上与库函数比较（角度按模 2π 比较）。这个单元格是正确的；把它改坏（沿 +x 接近、忘掉 `s_z`、去掉 φ），再运行一次。

# %%
from armbook.exercises.ch08_inverse_kinematics import compare_arm_angles, compare_wrist_centre

d6 = np.linalg.norm(analytic.p_flange_tcp)                  # TCP to wrist centre (m)
s_x, s_z = analytic.p_j1_shoulder[0], analytic.p_j1_shoulder[2]   # the shoulder in the J1 frame (m)
a, b, phi = analytic.a, analytic.b, analytic.phi             # upper arm, forearm (m), forearm offset angle (rad)


def my_wrist_centre(T_world_tcp):
    """p_wc = p_tcp - d6 · a, with a the tool's approach axis (arm6: the TCP frame's -x), m."""
    approach = -T_world_tcp[:3, 0]
    return T_world_tcp[:3, 3] - d6 * approach


def my_arm_angles(p_wc):
    """(q1, q2, q3) in rad for a wrist centre p_wc in the J1 frame: 4 rows, front/back x elbow ±."""
    x, y, z = p_wc
    q1_front = np.arctan2(-y, -x)                            # the arm's front (-x of link 1) faces p_wc
    rows = []
    for q1 in (q1_front, q1_front + np.pi):                  # front, back
        u = np.cos(q1) * x + np.sin(q1) * y - s_x            # p_wc in the arm's plane, from the shoulder
        w = z - s_z
        cos_theta2 = (u**2 + w**2 - a**2 - b**2) / (2 * a * b)    # law of cosines
        for theta2 in (np.arccos(cos_theta2), -np.arccos(cos_theta2)):
            q2 = np.arctan2(u, w) - np.arctan2(b * np.sin(theta2), a + b * np.cos(theta2))
            rows.append([q1, q2, theta2 - phi])
    return np.array(rows)


print(compare_wrist_centre(my_wrist_centre))
print(compare_arm_angles(my_arm_angles))

# %% [markdown]
# ## 交互演示：逐个查看各个解
#
# 滑块把机械臂画成每个解的样子（表中超出限位的值标为红色）；橙色的球和箭头标出目标。每一对腕部翻转解（0 和 1、2 和 3、……）看起来都一样：翻转让 J4 和 J6 各转半圈，而腕部的形状在这种变换下是对称的。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.ik import solution_browser

browser = solution_browser(T_goal)
browser.offline("solution", range(len(goal.solutions)), title="The analytic solutions for the target pose")
browser

# %% [markdown]
# ## 退化位姿，如实处理
#
# 有三类位姿会打破 8 个解这一数目，求解器会说明是哪一类：
#
# * **腕部奇异**（J5 = 0，零位姿就是如此）：J4 和 J6 绕同一条直线转动，所以只有 $q_4 + q_6$ 是确定的；只返回一种分配（J4 取自 `q_hint`），原因说明里会讲明这一点。
# * **肩部奇异**：腕部中心位于 J1 轴上；任意 J1 都可以。
# * **超出可达范围**：三角形无法闭合；没有解，原因说明里会给出距离。

# %%
zero_pose = analytic.solve(chain.fk(np.zeros(6)))
print(zero_pose.reason, "\n")
q2 = 0.3  # lean the upper arm forward and bend the elbow so that the wrist centre is right above J1
q3 = np.arcsin(-analytic.a * np.sin(q2) / analytic.b) - q2 - analytic.phi
overhead = analytic.solve(chain.fk(np.array([0.0, q2, q3, 0.3, 0.8, -0.2])))
print(overhead.reason, "\n")
print(analytic.solve(T_back).reason)

# %% [markdown]
# 最后一个就是“工具指回机器人”的位姿：它的腕部中心会位于 TCP 之外 $d_6$ 处，超出机械臂的可达范围。迭代法只能报告它卡住了；解析解则证明了这一点。
#
# ## 选出一个解
#
# 原书章节的四种策略中，`select_solution` 实现了与关节值有关的三种（“无碰撞”需要碰撞检测）：
#
# * **nearest**（最近）：使 $\|q - q_{current}\|$ 最小，运动最平顺；
# * **within limits**（在限位内）：按固定的分支顺序取第一个有效解，即一种偏好的构型；
# * **least motion**（最少运动，原书中的“最少能量”）：使 $\sqrt{\sum_k w_k\,\Delta q_k^2}$ 最小，$w_k$ 是关节 $k$ 带动的质量（kg），所以基座附近的关节权重更大。这样代价的单位是 √kg·rad（只有权重之间的比值有影响），它是用力大小的一个*替代指标*，而不是能量；能量需要知道每个关节的惯量和运动速度。
#
# nearest 和 least motion 只考虑有效解，并把每个角度取为离当前值最近的 2π 等价值（J6 在 +300° 和 −60° 时工具的滚转相同，但运动却大不相同）：

# %%
q_current = np.radians([-30.0, -20.0, 60.0, 90.0, -30.0, 200.0])
print("weights (kg swung per joint):", np.round(analytic.space.weights, 2))
for strategy in ("nearest", "within_limits", "least_motion"):
    s = select_solution(goal, q_current, strategy)
    print(f"{strategy:<14} -> {s.branch:<26} |Δq| = {np.linalg.norm(s.q - q_current):5.2f} rad, "
          f"largest joint move {np.degrees(np.abs(s.q - q_current).max()):6.1f} deg")

# %% [markdown]
# ## 练习 8.2：机械臂能取到的最近解
#
# 机械臂当前位于 $q_{now} = (-100, 45, -10, -95, -35, 340)°$，要到达目标位姿（`goal.solutions`，上面已列出）。“nearest” 应该取哪个解？不用 `select_solution`，用 numpy 算出来，并给出它的索引。单元格里是一个典型的初次尝试；修改它，再运行一次。
#
# <details><summary>提示</summary>
#
# 上面列表中的两条规则：只有在限位内的解才算数；J6 的 ±360° 范围内大多数角度都有两个副本：要用离 $q_{current}$ 较近的那个来比较（`s.space.nearest_alias(s.q, q_current)` 会给出它）。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# def distance(s):
#     return np.linalg.norm(s.space.nearest_alias(s.q, q_now) - q_now)
# my_answer = min((k for k, s in enumerate(goal.solutions) if s.within_limits),
#                 key=lambda k: distance(goal.solutions[k]))
# ```
#
# 得到解 1（front, elbow up, flip）：它的 J6 为 −165°，也可以取为 +195°，接近当前的 340°。`select_solution(goal, q_now, "nearest")` 选中的也是这个分支。
#
# </details>

# %%
from armbook.exercises.ch08_inverse_kinematics import check_exercise_8_2

q_now = np.radians([-100.0, 45.0, -10.0, -95.0, -35.0, 340.0])
my_answer = min(range(len(goal.solutions)), key=lambda k: np.linalg.norm(goal.solutions[k].q - q_now))
print(check_exercise_8_2(my_answer))

# %% [markdown]
# ## 练习 8.3：重启
#
# 从随机起点出发，位姿模式的求解常常停滞在某个关节限位上；一种常见的补救办法是从另一个随机构型**重启**。`exercise_8_3_setup()` 给出 200 个位姿和五组起点（`starts[k][i]`：目标 i 的第 k 个起点）。在最多使用 1、2、3 和 5 个起点时，`solver.solve(T, q0=..., mode="pose")` 分别能到达多少个目标？又有多少个位姿存在限位内的解析解（这是重启最好能做到的）？单元格里是一个初次尝试，还没有重启；修改它，再运行一次。
#
# <details><summary>提示</summary>
#
# 目标 i 的第 k 次尝试必须从 `starts[k][i]` 出发。为每个目标记录第一个到达它的起点；“最多 n 个起点”统计的是首次成功出现在第 n 个起点或更早的目标。第二个问题统计的是位姿，而不是解。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# ```python
# first_success = np.zeros(len(targets), dtype=int)  # 每个目标第一次被到达时所用的起点（1、2、……）；0：没有到达
# for i, T in enumerate(targets):
#     for k in range(len(starts)):
#         if solver.solve(T, q0=starts[k][i], mode="pose").success:
#             first_success[i] = k + 1
#             break
# reached = {n: int(((first_success > 0) & (first_success <= n)).sum()) for n in (1, 2, 3, 5)}
# valid_poses = sum(bool(analytic.solve(T).valid) for T in targets)
# ```
#
# 计数随每次重启增加，逐渐接近但达不到 200 个位姿；解析求解器表明这 200 个位姿都有限位内的解（每个目标都是某个限位内构型的 FK）。
#
# </details>

# %%
from armbook.exercises.ch08_inverse_kinematics import check_exercise_8_3, exercise_8_3_setup

targets, starts = exercise_8_3_setup()
n_first = sum(solver.solve(T, q0=starts[0][i], mode="pose").success for i, T in enumerate(targets))
reached = {1: n_first, 2: n_first, 3: n_first, 5: n_first}  # TODO: the restarts
valid_poses = sum(len(analytic.solve(T).valid) for T in targets)
print("reached:", reached, "| poses with a solution within the limits:", valid_poses)
print(check_exercise_8_3(reached, valid_poses))

# %% [markdown]
# ## 自我检测
#
# 1. 只求位置的求解返回了一个 $q$，它与生成目标的那个 $q$ 不同。这是 bug 吗？
# 2. 阻尼系数 λ 在权衡什么？在收敛图中从哪里能看出来？
# 3. 为什么球面腕使解析解成为可能？
# 4. $q_5 = 0$ 的位姿有什么特殊之处？解析求解器在那里返回什么？
# 5. 一个解和它的腕部翻转伙伴 $(q_4 + \pi, -q_5, q_6 + \pi)$：在 arm6 上（J4 ±190°，J5 ±135°，J6 ±360°），为什么其中一个在限位内时另一个也恰好在限位内？
# 6. 迭代求解器在一个通过了可达性检查的目标上失败了。说出两种可能的原因，以及查明是哪一种的方法。
#
# <details><summary>答案</summary>
#
# 1. 不是。位置只有 3 个数，而机械臂有 6 个关节：有一个 3 维的构型族都能到达它。求解器返回的是它的迭代从起点出发碰到的那一个。
# 2. 稳定性与速度的权衡：较大的 λ 在奇异位姿附近限制了步长（每单位误差绝不超过 1/(2λ)），但在奇异值与 λ 相当的地方都会减慢收敛，右图中靠近工作空间边缘的情形正说明了这一点。
# 3. 腕部关节让工具绕一个固定点转动，所以这个点的位置只取决于 J1..J3。于是问题分成一个 3 关节的位置问题（一个三角形）和随后一个 3 关节的姿态问题（欧拉角），两者都能解析求解。
# 4. J4 和 J6 绕同一条直线转动（腕部奇异）：只有 $q_4 + q_6$ 是确定的。求解器返回一种代表性的分配（J4 取自 `q_hint`），并在原因说明中讲明。
# 5. 它们的 J1..J3 相同。J5 的范围是对称的，所以 $q_5$ 在范围内时 $-q_5$ 也在；J4 的范围超过一整圈，J6 的范围是两整圈，所以 $q_4 + \pi$ 和 $q_6 + \pi$ 总有一个等价值落在范围内。因此限位总是成对地去掉解，解的个数总是偶数。
# 6. 这个位姿可能需要某个关节超出限位（在所有分支中，或者在迭代所趋向的那个分支中）；在那个位置上姿态可能无法达到；或者迭代在途中被某个限位挡住了。解析求解器能回答前两种：它列出所有解以及每个解超出的限位；从另一个 q 重启可以检验第三种。
#
# </details>
#
# ## 小结
#
# * IK 可能无解、有一个解或有多个解，好的求解器会报告是哪种情况。
# * 雅可比迭代法（FK、误差、雅可比矩阵、DLS 步、限位）适用于任何机械臂；α 决定收敛速率，λ 换来奇异位形附近的稳定性，是否成功由 FK 确认。
# * 球面腕（大多数工业机械臂都采用）把 IK 分解成一个腕部中心的三角形问题和一个腕部欧拉角问题：最多 8 个解析解，退化位姿会被标记出来。
# * 在多个解之间做选择本身就是一个决策：nearest、within limits、least motion。

# %% [markdown]
# ## 深入探讨：原书章节的故障排查表，在这个求解器中
#
# *常见的各种补救办法在 `solve_ik` 中分别位于何处（第 10 章会现场重现这些失败）；本书其余部分不依赖这一节。*
#
# | 症状 | 常见原因 | 本求解器中的对应 |
# |---|---|---|
# | 不收敛，关节乱跳 | 目标在工作空间之外 | 停滞检测；消息把距离与可达距离作比较 |
# | 突然“抽动”，关节狂转 | 在奇异位形附近使用了普通伪逆 | DLS 步，默认 λ = 0.02 |
# | 关节值超出限位 | 没有截断 | 每一步之后截断；J4/J6 绕 2π 回绕 |
# | 位置对，姿态错 | 只用了位置雅可比矩阵 | `mode="pose"` 把 $J_{pos}$ 和 $J_{rot}$ 叠在一起 |
# | 过期的雅可比矩阵 | 修改 qpos 后没有重新计算运动学（第 3 章） | 机械臂状态在每次计算雅可比矩阵之前都会重新计算 |
# | 每次运行答案都不同 | 有多个解；由起点决定 | 从当前 q 热启动（传入 `data` 时的默认做法） |
# | 冲过头、发散 | 步长太大 | 默认 α = 0.5；可以试试更小的值 |
# | 关节指令过大 | 在接近奇异的起点处遇到大误差 | `max_step` 限制每个关节每次迭代的移动量 |

# %% [markdown]
# ## 深入探讨：有无关节速度上限时的步长
#
# *“步长 α 与阻尼系数 λ”一节中关于 α 的建议背后的一次测量；本书其余部分不依赖这一节。*
#
# 150 个随机可达目标，位置模式，从 q = 0 出发，取三种步长，分别在默认上限（每个关节每次迭代 0.5 rad）下和不加上限时各运行一次：

# %%
alpha_targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(150, np.random.default_rng(1))]
print(f"{len(alpha_targets)} random reachable targets, position mode, from q = 0:")
for cap in (0.5, None):
    for a in (0.3, 0.5, 1.0):
        runs = [solver.solve(p, q0=np.zeros(6), alpha=a, max_step=cap) for p in alpha_targets]
        print(f"  max_step = {str(cap):<4}  α = {a}: {np.mean([r.success for r in runs]):6.1%} reached, "
              f"median {np.median([r.iterations for r in runs]):3.0f} iterations")

# %% [markdown]
# 有上限时，步长改变的主要是到达目标的快慢，而不是*能否*到达；没有上限时，α = 1 的完整步长会丢掉一些小步长仍能到达的目标。
#
# ## 深入探讨：500 种情形下的选解策略
#
# *每种选解策略平均需要多少关节运动；本书其余部分不依赖这一节。*
#
# 机械臂处于一个随机的限位内构型，下一个目标是另一个随机构型的 FK，共 500 次。“Weighted”（加权）是最少运动代价，其中权重除以了它们的平均值（这样权重无量纲，代价的单位是 rad，可以与 $\|\Delta q\|$ 比较）：

# %%
from armbook.studies.ch08_inverse_kinematics import compare_strategies

rng = np.random.default_rng(8)
Q_current, Q_next = chain.sample_q(500, rng), chain.sample_q(500, rng)
results = [analytic.solve(chain.fk(q)) for q in Q_next]
print("relative weights w_k / mean(w):", np.round(analytic.space.weights / analytic.space.weights.mean(), 2))
print(f"{'strategy':<14} {'mean |Δq|':>10} {'mean weighted':>14} {'mean largest move':>18} {'same as nearest':>16}")
for st in compare_strategies(results, Q_current):
    print(f"{st.strategy:<14} {st.mean_motion:8.2f} rad {st.mean_weighted:10.2f} rad {np.degrees(st.mean_largest):14.1f} deg "
          f"{st.agrees_with_nearest:15.0%}")

# %% [markdown]
# 固定的偏好构型比两种自适应策略都需要多得多的运动：它不考虑机械臂当前在哪里。nearest 和 least motion 通常一致；两者不同时，least motion 接受稍多一点的关节总行程，以便让重的关节少动一些。
#
# ## 深入探讨：迭代求解器会落在哪里？
#
# *检验原书章节的说法：迭代求解器“自然地趋向最近的解”；本书其余部分不依赖这一节。*
#
# 这种说法依赖于迭代从当前构型开始。取 200 个带种子的可达位姿，让迭代求解器（位姿模式）从一个随机的限位内构型出发，再把它的答案与离这个起点最近的解析解作比较：

# %%
from armbook.studies.ch08_inverse_kinematics import landing_study

study = landing_study(model, n=200, seed=8)
print(f"{study.n} targets from random starts:")
print(f"  converged to the analytic solution nearest the start: {study.nearest:3d} ({study.fraction_nearest:.0%})")
print(f"  converged to another analytic solution:               {study.other:3d}")
print(f"  did not converge:                                     {study.failed:3d}"
      f"  (with a joint at its limit: {study.failed_at_limit})")
print(f"  converged to no analytic solution:                    {study.unmatched:3d}")
print(f"  of those that converged, nearest: {study.fraction_nearest_of_converged:.0%}")

# %% [markdown]
# 这种说法只部分成立。迭代求解器收敛时，总是落在某个解析解上（见“converged to no analytic solution”那一行），但常常不是最近的那个；而且许多随机起点根本不收敛。迭代沿着*工具空间中*误差下降的方向前进，它在关节空间中走过的路径并不是最短的；途中常常被某个关节限位挡住。在想要的解附近出发（例如像交互演示那样，从上一个位姿热启动），才是让“最近”在实践中成立的原因。
#
# ## 深入探讨：解析解到底快多少？
#
# *解析解的速度优势在这台机器上、在 Python 中意味着什么；本书其余部分不依赖这一节。*
#
# 原书章节说解析解比迭代“快几个数量级”。这里比较的是：同样 100 个可达位姿；迭代求解器（位姿模式，从 q = 0 出发，默认设置）经过若干次雅可比迭代后返回*一个*解；`SphericalWristIK.solve` 返回*全部*（最多 8 个）解，每个都经 FK 验证；`solve_batch` 在一次向量化调用中对全部 100 个位姿做同样的事。每个时间都是按位姿计算的，汇总用的是中位数（少数失败的迭代求解会一直运行到停滞上限，耗时是其余的好几倍，会把平均值拉高；平均值也打印出来以作对照）。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a timing measurement, which varies from machine to machine and run to run
# (nbval 0.11 obeys only a bare marker line; the line above is the one with the reason)
import time

from armbook.ik_analytic_batch import solve_batch

poses = [chain.fk(q) for q in chain.sample_q(100, np.random.default_rng(2))]
solver.solve(poses[0], q0=np.zeros(6), mode="pose"), analytic.solve(poses[0])  # warm-up
t_iterative, t_analytic, iterative_runs = [], [], []
for T in poses:
    t0 = time.perf_counter()
    iterative_runs.append(solver.solve(T, q0=np.zeros(6), mode="pose"))
    t_iterative.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    analytic.solve(T)
    t_analytic.append(time.perf_counter() - t0)
t0 = time.perf_counter()
batch = solve_batch(analytic, np.array(poses))
t_batch = (time.perf_counter() - t0) / len(poses)
med_it, med_an = np.median(t_iterative), np.median(t_analytic)
ok = np.array([r.success for r in iterative_runs])
print(f"iterative, pose mode, one solution: median {med_it * 1e3:.3f} ms (mean {np.mean(t_iterative) * 1e3:.3f} ms), "
      f"median {np.median([r.iterations for r in iterative_runs]):.0f} iterations, {ok.mean():.0%} converged")
print(f"   converged solves: median {np.median(np.array(t_iterative)[ok]) * 1e3:.3f} ms; "
      f"failed: median {np.median(np.array(t_iterative)[~ok]) * 1e3:.3f} ms")
print(f"analytic, all solutions, one call per pose: median {med_an * 1e3:.3f} ms "
      f"-> {med_it / med_an:.1f}x faster by the medians ({np.mean(t_iterative) / np.mean(t_analytic):.1f}x by the means)")
print(f"analytic, batched ({len(poses)} poses in one call): {t_batch * 1e3:.4f} ms per pose -> {med_it / t_batch:.0f}x faster")

# %% [markdown]
# “几个数量级”究竟有几分成立？按单次调用计，在本书的 Python 代码中，解析解只比一次迭代求解快一点（迭代求解走的是快速路径 `armbook.ik_fast`：迭代结果相同，只是省去了内存分配），尽管它的算术量少得多（每个分支只有固定的几次开方和反正切，而迭代要做十几次甚至更多次的 FK、雅可比矩阵和线性求解）：在这样的规模下，两者的耗时都主要来自 Python 每次函数调用和每次小数组运算的开销，而不是算术本身。只有把这部分开销分摊到许多位姿上（批量调用）时，差距才会增大到一个数量级或更多。这种说法描述的是算术量，编译型代码会体现出来；在 Python 中，它只对批量求解器成立。
#
# `benchmarks/RESULTS.md` 对同样的单次调用比较做了计时（另外 1,000 个位姿，每次求解取中位数，两个求解器分块轮流运行），结论相同：一次求出全部八个解的解析调用，耗时约等于一次 α = 0.5 的迭代位姿求解，比 α = 1 时的一次迭代求解更慢。这里两个求解器在每个位姿上轮流运行，并比较中位数，与基准测试的做法一样；这个比值仍会随机器负载而变化。
#
# ## 深入探讨：arm6 实际上有多少个解？
#
# *关节限位如何减少 8 个分支；本书其余部分不依赖这一节。*
#
# “最多 8 个”数的是方程的分支。*实际*机械臂能用上其中的多少个，取决于它的关节限位。在 1,000 个带种子的可达位姿上（都是随机限位内构型的 FK，所以每个位姿至少有一个有效解）：

# %%
from armbook.demos.ik import count_histogram_figure

census = [analytic.solve(chain.fk(q)) for q in chain.sample_q(1000, np.random.default_rng(4))]
counts = np.array([len(r.valid) for r in census])
histogram = np.bincount(counts, minlength=9)
print("solutions within the limits -> number of poses:")
for k, c in enumerate(histogram):
    print(f"  {k}: {c:4d}")
print(f"most: {counts.max()}, fewest: {counts.min()}, mean: {counts.mean():.2f}; odd counts: {int((counts % 2).sum())}")
count_histogram_figure(counts)

# %% [markdown]
# 八个解的情况都出现了，但只占少数位姿；而且解的个数总是偶数：腕部翻转的一对解总是同时在限位内（见“自我检测”第 5 题）。哪些关节去掉了解：

# %%
broken = {name: 0 for name in analytic.space.names}
j2_back_over = 0
for r in census:
    for s in r.solutions:
        for name in s.limit_breaks:
            broken[name] += 1
        j2_back_over += s.shoulder == "back" and s.q[1] > analytic.space.upper[1]
print("joint limits (deg):", {n: (round(np.degrees(lo)), round(np.degrees(hi)))
                              for n, lo, hi in zip(analytic.space.names, analytic.space.lower, analytic.space.upper)})
print("solutions (of all 8 branches, 1,000 poses) that break each joint's limit:", broken)
print(f"of the J2 breaks, 'back' branches leaning back past J2's upper limit: {j2_back_over}")

# %% [markdown]
# 大部分是 J2 造成的：“back”分支让上臂从顶上向后仰，而 J2 只能后仰 67°（向前 155°）。其余由 J3、J5 和 J1（±170°：转台不能朝向正后方）承担；J4 和 J6 的范围都超过一整圈，从不让一个解失效。
