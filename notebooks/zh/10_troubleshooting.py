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
# [English](../10_troubleshooting.ipynb) · **中文**

# %% [markdown]
# # 10 · 故障排查图集
#
# **学习目标。** 学完本章，你能够
#
# 1. 根据症状认出逆运动学中七种典型的失败；
# 2. 有意复现这些失败，并加以测量；
# 3. 施加修复，并用数字证明它有效；
# 4. 用五步检查清单，根据数字诊断一次失败的 IK 运行，而不是靠猜。
#
# 每一行先给出**症状**，在本书的机械臂上当场重现（`arm6` 及其 `end_effector` site（标记点），三连杆平面机械臂及其 `tip`）；然后是**原因**；最后是**解决办法**，实际施加并加以测量。出问题的版本使用 `armbook.troubleshooting` 中的 `naive_ik`，也就是初次写出的 IK 循环 $q \leftarrow q + \alpha\,J^{+} e$，没有裁剪，没有步长限制，也没有停滞检测。这些修复 `armbook.ik.solve_ik`（第 8 章）都已经做了。
#
# | 行 | 症状 | 原因 | 解决办法 |
# |---|---|---|---|
# | [1](#第-1-行：不收敛，关节乱跳) | 不收敛，关节乱跳 | 目标在工作空间之外 | 先做距离快速检查；如实报告失败 |
# | [2](#第-2-行：机械臂抽搐) | 突然“抽搐”，关节转好几圈 | 在奇异位形附近使用普通伪逆 | 阻尼最小二乘，λ = 0.02 |
# | [3](#第-3-行：关节值超出限位) | 关节值超出限位 | 没有裁剪 | 每一步之后裁剪 |
# | [4](#第-4-行：位置对，姿态错) | 位置对，姿态错 | 只用了位置雅可比矩阵 | 叠加 $J_{pos}$ 与 $J_{rot}$（6 x 6） |
# | [5](#第-5-行：雅可比矩阵过期或全为零) | 雅可比矩阵过期或全为零 | 没有重新计算运动学 | `mj_forward`，或 `mj_kinematics` + `mj_comPos` |
# | [6](#第-6-行：每个起点给出不同的答案) | 每个起点给出不同的答案 | 存在多个解 | 从当前构型热启动 |
# | [7](#第-7-行：迭代振荡) | 迭代振荡或发散 | 步长 α 过大 | 减小 α，或限制关节步长 |

# %%
from armbook.language import set_language

set_language("zh")

# %%
import numpy as np

# Built on armbook.troubleshooting (this chapter's concept module)
from armbook.demos.troubleshooting import error_figure
from armbook.fk import KinematicChain
from armbook.ik import IKSolver, orientation_error, solve_ik
from armbook.jacobian import site_jacobian
from armbook.joints import JointRangeError, check_q, set_q
from armbook.models import load, site_id
from armbook.troubleshooting import distinct_configurations, naive_ik
from armbook.workspace import quick_distance_test, reach_bound

import mujoco  # after armbook, which chooses the GL backend

arm, arm_data = load("arm6")
planar, planar_data = load("planar_3link")
chain = KinematicChain.from_model(arm, "end_effector")
deg = np.degrees

# %% [markdown]
# ## 第 1 行：不收敛，关节乱跳
#
# ### 症状
#
# 让 6 轴机械臂去够肩部前方 0.9 m 处的一个点，用普通循环迭代 20 次。误差始终降不下来，关节每一步都跳动几十到几百度：

# %%
bound = reach_bound(arm, "end_effector")  # the shoulder (J2 axis) and the fixed lengths after it
p_shoulder, lengths = bound.p_world, bound.lengths
far_target = p_shoulder + np.array([-0.9, 0.0, 0.0])
run = naive_ik(arm, arm_data, far_target, site="end_effector", q0=np.zeros(6), step="pinv", iterations=20)
print("error per iteration (m):   ", " ".join(f"{e:.2f}" for e in run.error))
print("largest joint jump (deg):  ", " ".join(f"{s:.0f}" for s in deg(run.steps)))
print(f"smallest error met: {run.error.min():.3f} m; joints outside their limits at the end: {run.outside_limits()}")

# %%
error_figure({"plain pseudo-inverse loop, target out of reach":
              {name: deg(run.q[:, k]) for k, name in enumerate(run.joints)}},
             ylabel="joint angle [deg]", logy=False)

# %% [markdown]
# ### 原因
#
# 目标在工作空间之外。没有任何构型能到达它，所以每一步瞄准的都是不可能的东西；机械臂朝它伸展，而伸直正是一个奇异位姿（第 2 行），于是伪逆把关节甩来甩去。
#
# ### 解决办法
#
# 求解之前先筛查目标。第 4 章的距离快速检查需要一个基点和各连杆长度；`reach_bound` 从模型中读出这两者（基点取 J2 轴，无论 J1 怎样转动它都不动；长度取从那里到工具的各段固定距离）。比这些长度之和还远的目标肯定不可达。即便硬要求解，求解器也会停下来并说明原因：

# %%
print("shoulder (J2 anchor):", p_shoulder, "m; link lengths from the model:", np.round(lengths, 4), "m")
print("quick test:", quick_distance_test(far_target, p_shoulder, lengths))
result = solve_ik(arm, None, far_target, q0=np.zeros(6))
print(f"solve_ik: success {result.success}, reason {result.reason!r} after {result.iterations} iterations")
print(result.message)
print("returned q inside the limits:", bool(np.all((result.q >= chain.lower) & (result.q <= chain.upper))))
verdict = quick_distance_test(far_target, p_shoulder, lengths)
print(f"best attempt {result.residual:.4f} m from the target; no configuration can come closer than "
      f"{verdict.distance - verdict.total_length:.4f} m")

# %% [markdown]
# 最好的尝试就是机械臂朝目标伸直，偏差已接近可能的最小值，而消息说明了为什么不可能更好。
#
# ## 第 2 行：机械臂抽搐
#
# ### 症状
#
# 平面机械臂几乎竖直站立，$q = (\varepsilon, -\varepsilon, \varepsilon/2)$，ε = 0.001 rad，要求它把末端往回收一厘米，这个目标完全可达。普通伪逆循环的结果：

# %%
from armbook.singularity import sigma_min
from armbook.studies.ch07_singularities import near_straight_q, planar_jacobian

q_straight = near_straight_q(0.001)
J_xz, plane = planar_jacobian(planar, planar_data, q_straight)
tip_now = planar_data.site_xpos[site_id(planar, "tip")].copy()
pull_in = tip_now - np.array([0.0, 0.0, 0.01])
print(f"σ_min of the {plane} Jacobian at the start: {sigma_min(J_xz):.5f} m/rad")
pinv_run = naive_ik(planar, planar_data, pull_in, site="tip", q0=q_straight, step="pinv", iterations=10)
print("step sizes |Δq| (rad): ", " ".join(f"{s:.3f}" for s in pinv_run.step_norms))
print(f"first step: {pinv_run.step_norms[0]:.1f} rad = {pinv_run.step_norms[0] / (2 * np.pi):.1f} turns")
print("error (m):             ", " ".join(f"{e:.3f}" for e in pinv_run.error))

# %% [markdown]
# ### 原因
#
# 在奇异位形附近，工具的某个运动方向几乎丢失：雅可比矩阵在这个方向上只乘以一个极小的奇异值 σ，而伪逆要除以 σ（第 7 章）。沿这个方向的一厘米就变成了关节的好几圈，末端被甩到工作空间的另一头。
#
# ### 解决办法
#
# 阻尼最小二乘 $\Delta q = J^\top (J J^\top + \lambda^2 I)^{-1} e$，取 λ = 0.02 m/rad，对任何方向的放大都不超过 $1/(2\lambda)$。下面是同一个循环，只换了步长公式，然后是本书的求解器（默认用 DLS，λ = 0.02）：

# %%
dls_run = naive_ik(planar, planar_data, pull_in, site="tip", q0=q_straight, step="dls", lam=0.02, iterations=10)
print("step sizes |Δq| (rad): ", " ".join(f"{s:.3f}" for s in dls_run.step_norms))
print("error (m):             ", " ".join(f"{e:.1e}" for e in dls_run.error))
print(f"DLS: converged {dls_run.converged} after {dls_run.iterations} steps, largest step {dls_run.step_norms.max():.3f} rad")
print("solve_ik:", solve_ik(planar, None, pull_in, site="tip", q0=q_straight))

# %% [markdown]
# DLS 的头几步很小，因为 DLS 不肯沿几乎丢失的方向多走；随着机械臂弯曲，σ 变大，步子也就恢复正常。
#
# ## 第 3 行：关节值超出限位
#
# ### 症状
#
# 平面机械臂的 J2 最多只能弯到 67°（模型中 `range="-2.7 1.17"`）。朝点 (0.4, 0, 0) m 运行的普通 DLS 循环收敛得很好，返回的 J2 却远远超出这个范围：

# %%
target_low = np.array([0.4, 0.0, 0.0])
q_start = np.array([0.3, 0.3, 0.3])
free_run = naive_ik(planar, planar_data, target_low, site="tip", q0=q_start, step="dls", alpha=0.5, iterations=60)
print(f"converged {free_run.converged} after {free_run.iterations} steps: q = {deg(free_run.q[-1]).round(1)} deg")
print("limits (deg):", [f"[{lo:.0f}, {hi:.0f}]" for lo, hi in zip(deg(free_run.lower), deg(free_run.upper))])
planar_data.qpos[:3] = free_run.q[-1]
mujoco.mj_kinematics(planar, planar_data)  # MuJoCo computes the pose of any qpos, in range or not
print(f"MuJoCo puts the tip {np.linalg.norm(planar_data.site_xpos[site_id(planar, 'tip')] - target_low):.1e} m "
      "from the target, without a warning")
try:
    check_q(IKSolver(planar, "tip").joints, free_run.q[-1])
except JointRangeError as err:
    print("check_q:", err)

# %% [markdown]
# ### 原因
#
# 循环中没有任何地方知道限位，MuJoCo 也不会报错：运动学计算（`mj_kinematics`、`mj_forward`）对你给的任何 `qpos` 都会算出位姿，限位只在仿真时作为约束力起作用。只有 `check_q` 这样的范围检查才会发现；真实的机械臂则会拒绝执行该指令，或者撞上机械限位。
#
# ### 解决办法
#
# 每一步之后裁剪，$q \leftarrow \mathrm{clip}(q + \alpha\Delta q, q_{min}, q_{max})$，这样迭代只会经过允许的构型，并在其中找到答案。`naive_ik` 加上 `clip=True` 正是这样做的；`solve_ik` 也会裁剪，并且把停在限位上的关节本应承担的那份运动交给其他关节：

# %%
clipped_run = naive_ik(planar, planar_data, target_low, site="tip", q0=q_start, step="dls", alpha=0.5,
                       iterations=60, clip=True)
print(f"clipped loop: converged {clipped_run.converged} after {clipped_run.iterations} steps, "
      f"q = {deg(clipped_run.q[-1]).round(1)} deg, outside limits: {clipped_run.outside_limits()}")
fixed = solve_ik(planar, None, target_low, site="tip", q0=q_start)
print(f"solve_ik: {fixed}; q = {deg(fixed.q).round(1)} deg")
check_q(IKSolver(planar, "tip").joints, fixed.q)
print("check_q accepts it: J2 rests on its limit and J3 bends further instead")

# %% [markdown]
# ## 第 4 行：位置对，姿态错
#
# ### 症状
#
# 目标是一个完整的位姿：$q_{goal} = (20, -35, 40, 10, -60, 15)°$ 时的 TCP 位姿，即第 8 章的例子。只用 3 行的位置雅可比矩阵求解能到达该点，但工具指向了别处：

# %%
q_goal = np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0])
T_goal = chain.fk(q_goal)
position_only = solve_ik(arm, None, T_goal[:3, 3], q0=np.zeros(6))
T_reached = chain.fk(position_only.q)
print(position_only)
print(f"orientation error: {deg(np.linalg.norm(orientation_error(T_goal[:3, :3], T_reached[:3, :3]))):.1f} deg")
print("tool axis wanted: ", (-T_goal[:3, 0]).round(3), " reached:", (-T_reached[:3, 0]).round(3))

# %% [markdown]
# ### 原因
#
# 三个位置方程定不住六个关节：只要求一个点时，机械臂还多出三个关节，循环会停在无穷多个答案中最先碰到的那一个。姿态从来就不在问题之中。
#
# ### 解决办法
#
# 把姿态误差（还差的那部分旋转 $R_{target} R(q)^\top$，表示为轴乘以角度）加入误差向量，把三行转动部分 $J_{rot}$（MuJoCo 的 `jacr`）加入雅可比矩阵，得到 6 x 6 的雅可比矩阵：`mode="pose"`。

# %%
J_pos, J_rot = site_jacobian(arm, arm_data, "end_effector", IKSolver(arm).joints)
print("position rows", J_pos.shape, "+ rotational rows", J_rot.shape, "=", np.vstack([J_pos, J_rot]).shape)
pose_result = solve_ik(arm, None, T_goal, q0=np.zeros(6), mode="pose")
T_pose = chain.fk(pose_result.q)
print(pose_result)
print(f"orientation error: {deg(np.linalg.norm(orientation_error(T_goal[:3, :3], T_pose[:3, :3]))):.3f} deg; "
      f"position error {np.linalg.norm(T_pose[:3, 3] - T_goal[:3, 3]) * 1000:.3f} mm")

# %% [markdown]
# ## 第 5 行：雅可比矩阵过期或全为零
#
# **症状。** 新的关节值写入 `data.qpos` 之后，`mj_jacSite` 悄无声息地返回*旧*构型的雅可比矩阵（在全新的 `MjData` 上则是全零矩阵，也就是原始章节表格中提到的情形），循环于是沿着属于另一个位姿的方向迈步。
#
# **解决办法。** 读取之前先重新计算：`mujoco.mj_forward(model, data)`（或 `mj_kinematics` + `mj_comPos`，`site_jacobian` 默认就会运行它们）。[第 3 章](03_forward_kinematics.ipynb#陷阱：修改-qpos-之后的过期结果)专门讲解并测量了这个陷阱。
#
# ## 第 6 行：每个起点给出不同的答案
#
# ### 症状
#
# 同一个目标位姿，即第 4 行的 $T_{goal}$，在位姿模式下从八个随机起点求解。每个收敛的答案都是对的（其正运动学都能重现目标），但它们的关节值并不相同：

# %%
solver = IKSolver(arm, "end_effector")
starts = chain.sample_q(8, np.random.default_rng(3))
answers = [solver.solve(T_goal, q0=q0, mode="pose", tol=1e-8, tol_rot=1e-8) for q0 in starts]
converged = [r.q for r in answers if r.success]
print(f"{len(converged)} of {len(starts)} starts converged; "
      f"largest FK error of those: {max(np.abs(chain.fk(q) - T_goal).max() for q in converged):.1e}")
for q in distinct_configurations(converged):
    print("  q =", deg(q).round(1), "deg")

# %% [markdown]
# ### 原因
#
# 6 轴机械臂的一个位姿最多有八个解（肩、肘、腕各有两种形态；第 8 章用解析法把它们全部求出），而只要求位置时则有一整族解。迭代从起点出发一路下坡，落在那个方向上碰到的解上。
#
# ### 解决办法
#
# 从机械臂*当前所在*的构型出发（即热启动，把机械臂的 `MjData` 传给 `solve_ik` 时的默认做法）。假设机械臂处于“back”构型，下一个目标是同一位姿再抬高 2 cm。从零开始的冷启动会让整条机械臂转一大圈；热启动只让它动一点点，到达解析解中所说的最近解：

# %%
from armbook.so3 import angle_difference
from armbook.ik_analytic import SphericalWristIK
from armbook.ik_choice import select_solution

analytic = SphericalWristIK(arm, "end_effector")
q_now = next(s.q for s in analytic.solve(T_goal).solutions if s.branch.startswith("back, elbow up"))
T_next = T_goal.copy()
T_next[2, 3] += 0.02
cold = solve_ik(arm, None, T_next, q0=np.zeros(6), mode="pose", tol=1e-8, tol_rot=1e-8)
set_q(arm, arm_data, solver.joints, q_now)  # the arm stands at q_now ...
warm = solve_ik(arm, arm_data, T_next, mode="pose", tol=1e-8, tol_rot=1e-8)  # ... and no q0: start there
nearest = select_solution(analytic.solve(T_next), q_now, "nearest")
for label, r in (("cold start", cold), ("warm start", warm)):
    move = np.abs(angle_difference(r.q, q_now))
    print(f"{label}: {r.reason}, largest joint move from the current q {deg(move.max()):6.1f} deg")
print(f"warm start = closed-form '{nearest.branch}' (nearest to the current q): "
      f"{np.abs(angle_difference(warm.q, nearest.q)).max() < 1e-6}")

# %% [markdown]
# 对只要求位置的任务，另一个办法是加一个偏向期望关节值的零空间偏置；[第 9 章](09_redundancy.ipynb)在这台机械臂上测量了这两种办法。
#
# ## 第 7 行：迭代振荡
#
# ### 症状
#
# 平面机械臂向上弯在 $q = (0.3, 0.3, 0.3)$ rad，要去它前下方的点 (0.65, 0, −0.35) m，这个点是可达的。关掉关节步长限制（`max_step=None`）、取完整步长 α = 1 的求解器始终到不了：

# %%
planar_solver = IKSolver(planar, "tip")
low_target = np.array([0.65, 0.0, -0.35])
q_bent = np.array([0.3, 0.3, 0.3])
by_alpha = {a: planar_solver.solve(low_target, q0=q_bent, alpha=a, max_step=None) for a in (1.0, 0.5, 0.3, 0.2)}
for a, r in by_alpha.items():
    print(f"α = {a}: {r.reason:<9} after {r.iterations:2d} iterations, error {r.residual:.1e} m")
print("α = 1, last errors (m):", " ".join(f"{e:.3f}" for e in by_alpha[1.0].history[-9:]))

# %% [markdown]
# ### 原因
#
# 步长 $\Delta q$ 解的是*线性化*问题 $\Delta x \approx J\,\Delta q$，它只对小步成立。离目标较远时完整的一步会越过目标；这里它陷入了三个构型的循环（上面最后几个误差每三个重复一次），α = 0.5 也好不到哪里去。误差不会无限增大，因为工具离目标再远也超不过可达范围：在我们的机械臂上，“发散”指的是误差始终稳定不下来，或者顶着限位停滞。
#
# ### 解决办法
#
# 只走一步的一部分（α 取 0.1 到 0.3），或者保持 α 不变，但限制每次迭代中任一关节的最大移动量（`max_step`，`solve_ik` 中默认为 0.5 rad）。（本章末尾的深入专题在 6 轴机械臂上测量了这两种办法。）

# %%
capped = planar_solver.solve(low_target, q0=q_bent, alpha=1.0, max_step=0.5)
print(f"α = 1 with max_step = 0.5 rad: {capped}")
error_figure({"planar arm, max_step off": {f"α = {a}": r.history for a, r in by_alpha.items()},
              "α = 1": {"max_step off": by_alpha[1.0].history, "max_step = 0.5 rad": capped.history}},
             tol=1e-4)

# %% [markdown]
# ## IK 调试检查清单
#
# 当一次 IK 调用失败或表现异常时，按顺序问这五个问题：
#
# 1. **目标在工作空间之内吗？** 把它到肩部的距离与各连杆长度之和相比；够不着的目标只能失败（[第 1 行](#第-1-行：不收敛，关节乱跳)）。
# 2. **当前构型接近奇异吗？** 看雅可比矩阵的最小奇异值：它极小就意味着工具的某个方向要付出巨大的关节运动（[第 2 行](#第-2-行：机械臂抽搐)）。
# 3. **步长加了阻尼吗？** 普通伪逆在奇异位形附近会发散，阻尼最小二乘则不会（[第 2 行](#第-2-行：机械臂抽搐)）。
# 4. **步长合理吗？** 太大会越过目标，甚至永远循环下去；太小只会慢慢爬；限制每次迭代中每个关节的移动量可以挡住最糟的情况（[第 7 行](#第-7-行：迭代振荡)）。
# 5. **关节限位得到遵守了吗？** 每一步之后都要裁剪，否则得到的答案可能是机械臂根本做不到的（[第 3 行](#第-3-行：关节值超出限位)）。
#
# 清单上还应加两条：位姿目标需要完整的 6 行雅可比矩阵（[第 4 行](#第-4-行：位置对，姿态错)），而雅可比矩阵必须来自针对当前关节值重新计算的运动学（[第 5 行](#第-5-行：雅可比矩阵过期或全为零)）。
#
# ## 练习 10.1：根据数字说出故障
#
# 下面是普通循环 `naive_ik` 的五次运行记录（位置目标，每次迭代都重新计算雅可比矩阵）。下一个单元格为每次运行打印出：参数设置，目标到肩部的距离与可达半径的对比，σ_min（起点处的值和运行中的最小值），每次迭代的误差和最大关节步长，以及最后超出限位的关节。请指出图集中哪一行（1 到 7）的*原因*能解释每个情形；一行可以解释多个情形。预存的答案只看表面症状：改掉它，再运行一次单元格。
#
# <details><summary>提示</summary>
#
# 让每个情形按顺序过一遍检查清单：先做距离快速检查（距离与可达半径相比），再看起点处的 σ_min，然后看误差是否稳定下来，最后看限位。一次运行可能表现出某一行的症状，原因却属于另一行：朝够不着的目标伸展的机械臂，途中会经过奇异位形附近。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# * A：第 7 行。目标可达，σ_min 保持在 0.103 m/rad，误差在约 0.57 m 和 0.74 m 之间来回跳，始终不稳定：完整的一步越过目标，陷入了循环。
# * B：第 1 行。距肩部 0.963 m，超出 0.900 m 的可达半径：误差来回跳，是因为哪一步都落不到目标上；这里已经在用 DLS，改任何 α 或 λ 都无济于事。
# * C：第 2 行。起点处 σ_min = 0.00025 m/rad，伪逆的第一步把 2 cm 的误差变成了一米多，循环只好再摸索着回来。DLS 可以解决。
# * D：第 3 行。它平稳收敛，但 j2 超出了限位：每一步之后都要裁剪。
# * E：第 1 行。距 arm6 的肩部 0.748 m，超出其 0.657 m 的可达半径；抽搐和超出限位的关节，正是普通循环面对不可能的目标时的表现。
#
# ```python
# my_diagnosis = {"A": 7, "B": 1, "C": 2, "D": 3, "E": 1}
# ```
#
# </details>

# %%
from armbook.exercises.ch10_troubleshooting import check_exercise_10_1, diagnosis_traces

for trace in diagnosis_traces().values():
    print(trace)

# %%
my_diagnosis = {"A": 1,   # it never converges: out of reach?
                "B": 7,   # the error bounces about: step too large?
                "C": 7,   # one huge jump: step too large?
                "D": 3,   # converged, j2 outside its limits
                "E": 2}   # a 855-degree jump: a singularity, so raise λ?
print(check_exercise_10_1(my_diagnosis))

# %% [markdown]
# ## 练习 10.2：修好这次调用，或者说明它修不好
#
# 平面机械臂从 $q_0$ = (0.2, 0.3, 0.9) rad 出发，由关掉步长限制的求解器送往两个目标 P 和 Q：`run_settings(label, alpha, lam)` 调用的是 `planar_solver.solve(target, q0=q0, alpha=alpha, lam=lam, max_step=None)`。取 α = 1 时两个都失败（见下一个单元格）。请为每个目标选一个 (0, 1] 内的 α，愿意的话再选一个 λ（m/rad，默认 0.02），使调用收敛；如果任何设置都不行，就回答 `None`。检查器会实际运行你的设置。预存的答案是典型的第一次尝试：改掉它，再运行一次单元格。
#
# <details><summary>提示</summary>
#
# 调任何参数之前，先用距离快速检查筛查两个目标（`reach_bound(planar, "tip")` 给出肩部位置和各段长度）。对可达的目标，不断减小 α，直到调用收敛；λ 只起阻尼步长的作用。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# P 通过了快速检查，用较小的步长就能收敛，例如 α = 0.2；更大的步长会把机械臂甩到 j2 和 j3 的限位上，在那里停滞。Q 在可达范围之外，所以任何设置都无法比约 2 cm（它的距离与可达半径之差）更接近：答案是 `None`，办法是在求解之前筛查这类目标。
#
# ```python
# bound = reach_bound(planar, "tip")
# for label in ("P", "Q"):
#     print(label, quick_distance_test(EXERCISE_10_2[label], bound.p_world, bound.lengths))
# my_settings = {"P": {"alpha": 0.2}, "Q": None}
# ```
#
# </details>

# %%
from armbook.exercises.ch10_troubleshooting import EXERCISE_10_2, check_exercise_10_2, run_settings

for label in ("P", "Q"):
    r = run_settings(label, alpha=1.0)
    print(f"{label} = {EXERCISE_10_2[label]} m, α = 1: {r.reason} after {r.iterations} iterations, {r.residual:.3f} m away")

# %%
my_settings = {"P": {"alpha": 0.5, "lam": 0.1},   # half the step, five times the damping
               "Q": {"alpha": 0.5, "lam": 0.1}}   # or None, if no setting can converge
print(check_exercise_10_2(my_settings))

# %% [markdown]
# ## 自我检测
#
# 1. 一个目标通过了距离快速检查，求解器却仍然失败。是检查错了吗？
# 2. 为什么伪逆在奇异位形*附近*会抽搐，而*恰好在*奇异位形上却很安静？
# 3. MuJoCo 接受了一个超出关节范围的 `qpos` 而没有报错。为什么？问题会在哪里暴露出来？
# 4. 只求位置的解把工具放到了正确的点上，夹爪却是倒着的。换成 `mode="pose"` 时，雅可比矩阵和误差各有什么变化？
# 5. 你的 IK 循环收敛很慢，而且方向古怪，但雅可比矩阵并不为零。首先应该检查什么？
# 6. 为什么热启动通常会给出“最近”的解？什么时候不会？
#
# <details><summary>答案</summary>
#
# 1. 不是：这个检查只能证明不可达。通过检查之后还剩下关节限位、内部空洞、碰撞和姿态，其中任何一项都仍可能使目标不可达。
# 2. 恰好在奇异位形上 σ 为 0，`np.linalg.pinv` 把这个方向截断为零运动；而在它旁边，σ 极小却高于截断阈值，步长就是 $|\Delta x|/\sigma$。
# 3. 运动学计算不管限位；限位只在 MuJoCo 仿真时作为约束力起作用。真实的机械臂则会拒绝执行该指令，或者撞上机械限位。
# 4. 雅可比矩阵增加了三行转动部分（3 x 6 变成 6 x 6），误差则在位置误差旁边增加了还差的那部分旋转，用轴乘以角度表示。
# 5. 检查雅可比矩阵是否针对当前的 `qpos` 计算：每次修改之后都要调用 `mj_forward`（或 `mj_kinematics` 和 `mj_comPos`）。过期的雅可比矩阵看上去完全正常（第 3 章）。
# 6. 从某个解附近出发、以小步前进，会一直留在这个解的吸引域内。目标移动很大、途中有关节限位挡路，或者起点与目标之间隔着奇异位形，都可能把它带到别处。
#
# </details>
#
# ## 小结
#
# * 不可达的目标会让普通循环乱跳；用距离快速检查筛查它。
# * 在奇异位形附近，伪逆会指令关节转上整圈；阻尼最小二乘（λ = 0.02）让每一步都保持有界。
# * 不做裁剪的循环会返回机械臂做不到的关节值；每一步之后都要裁剪。
# * 只求位置的 IK 让姿态听天由命；完整的位姿需要 6 x 6 的雅可比矩阵。
# * 每次修改 `qpos` 之后都要重新计算运动学，否则雅可比矩阵就过期了（第 3 章）。
# * 多个解是正常的；从当前构型热启动会选中附近的那个。
# * 完整的一步可能越过目标而陷入循环；减小 α 或限制每个关节的步长即可解决。
# * 按检查清单的顺序阅读失败运行的数字：某一行的症状（抽搐、来回跳的误差）可能出自另一行的原因（目标不可达）。

# %% [markdown]
# ## 深入专题：6 轴机械臂上的步长
#
# *在 arm6 上，有无步长限制时完整步长各失败多少次；第 7 行是在平面机械臂上展示这种失败的，后面的内容都不依赖这项测量。*
#
# 从 q = 0 出发，针对 100 个随机的可达目标（第 8 章用更多目标做了测量）：

# %%
targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(100, np.random.default_rng(10))]
reached = {}
for a, cap in ((1.0, None), (0.2, None), (1.0, 0.5)):
    reached[a, cap] = sum(solver.solve(p, q0=np.zeros(6), alpha=a, max_step=cap).success for p in targets)
    print(f"arm6, α = {a}, max_step = {cap}: {reached[a, cap]} of {len(targets)} reached")
full_capped, small = reached[1.0, 0.5], reached[0.2, None]
verdict = (f"as many of these targets as α = 0.2 without it ({small})" if full_capped == small else
           f"{abs(full_capped - small)} {'more' if full_capped > small else 'fewer'} of these targets than "
           f"α = 0.2 without it ({full_capped} against {small})")
print(f"with solve_ik's default step limit, α = 1 reached {verdict}")

# %% [markdown]
# 在这些目标上，完整步长只有在关掉步长限制时才会失败（对比第一行和第三行），所以第 7 行改在平面机械臂上展示这种失败。最后一行的措辞由计数生成，比较了默认限制下的完整步长与不加限制的小步长 α = 0.2。
