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
# [English](../04_workspace.ipynb) · **中文**

# %% [markdown]
# # 4 · 二连杆机械臂的工作空间
#
# **学习目标。** 学完本章，你能够
#
# 1. 说出平面二连杆机械臂能到达哪些点，并用两个半径加以证明；
# 2. 找出到达某一点的两种肘部构型，或者说明为什么一种也没有；
# 3. 对任意机械臂使用距离快速检查，并说明它无法告诉你什么；
# 4. 观察一台真实的 MuJoCo 机械臂如何填满它自己的工作空间。
#
# 机械臂的**工作空间**（workspace）是其工具所能到达的全部位置的集合。对大多数机械臂来说，它的形状很复杂。而对仍有教学意义的最简单的机械臂——平面内的两根连杆——它是一个圆环，其一切性质都由两个数决定。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import numpy as np

# Built on armbook.workspace, armbook.planar (this chapter's concept modules)
from armbook.exercises.ch04_workspace import check_exercise_4_1, check_exercise_4_2, check_exercise_4_3
from armbook.planar import fk_2link, ik_2link
from armbook.workspace import annulus_radii, quick_distance_test, reach_report

# %% [markdown]
# ## 两个半径决定一切
#
# 设肩部位于原点，上臂连杆长 $L_1$，前臂长 $L_2$，两者都绕 $Y$ 轴转动，因此末端在 $XZ$ 平面内运动（$Z$ 轴朝上）。无论关节角取何值，末端到肩部的距离都是 $r = \sqrt{x^2 + z^2}$，而由肩部–肘部–末端构成的三角形给出
#
# $$|L_1 - L_2| \;\le\; r \;\le\; L_1 + L_2 .$$
#
# 上界对应手臂完全伸直，下界对应手臂完全折回。介于两者之间的每个距离都对应某个肘部角度，而肩部可以把这一距离转向任意方向。因此工作空间恰好是一个**圆环**（annulus）：半径为 $L_1 + L_2$ 的圆盘，中间挖去一个半径为 $|L_1 - L_2|$ 的孔。本章的机械臂取 $L_1 = 0.3$ m、$L_2 = 0.25$ m：

# %%
L1, L2 = 0.3, 0.25
r_min, r_max = annulus_radii(L1, L2)
print(f"inner radius |L1 - L2| = {r_min:.3f} m, outer radius L1 + L2 = {r_max:.3f} m")

# %% [markdown]
# 用这两个半径检验本章的四个示例点。原点最值得注意：肩部本身是*不可*达的，因为前臂比上臂短，无法把末端一直折回到肩部。

# %%
for p in [(0.4, 0.2), (0.6, 0.0), (0.1, 0.05), (0.0, 0.0)]:
    report = reach_report(p, L1, L2)
    print(f"{str(p):>12}: {'reachable  ' if report else 'unreachable'}  {report.reason}")

# %% [markdown]
# ## 环内每个点都有两种肘部构型
#
# 在圆环内部，每个点都有两种到达方式，二者关于肩部到该点的连线互为镜像：肘部在一侧（$q_2 > 0$）或在另一侧（$q_2 < 0$）。余弦定理给出 $q_2$，随后即可求出 $q_1$（见 `armbook.ik.ik_2link`）。每个解都通过 `fk_2link` 正向计算一遍来检验：

# %%
target = np.array([0.4, 0.2])
result = ik_2link(target, L1, L2)
for name, q in result.solutions.items():
    error = np.linalg.norm(fk_2link(q, L1, L2) - target)
    print(f"{name}: q = {np.degrees(q).round(2)} deg, FK error {error:.1e} m")

# %% [markdown]
# 在圆环外部没有解可返回，辅助函数会如实说明，而不是凭空编造角度：

# %%
print(ik_2link((0.6, 0.0), L1, L2))

# %% [markdown]
# ## 交互演示：移动目标点，改变连杆长度
#
# 拖动 `x` 和 `z` 来移动星号：它在环内变绿，在环外变红。若该点可达，图中会画出机械臂以两种肘部构型（实线和虚线）到达它的样子。改变 `L1` 和 `L2`，观察圆环的变化：两根连杆等长时孔完全闭合，长度相差很大时孔会变大。在导出的 HTML 中（没有运行 Python），演示下方两个预先渲染好的滑动条分别展示了目标点沿一条直线移动和前臂逐渐变长的情形。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.workspace import annulus_explorer

explorer = annulus_explorer(L1, L2, point=(0.4, 0.2))
explorer.offline("x", np.linspace(-0.9, 0.9, 37), title="Move the point along z = 0.02 m", hold={"z": 0.02})
explorer.offline("L2", np.linspace(0.05, 0.5, 19), title="Grow the forearm L2 (point fixed)")
explorer

# %% [markdown]
# （第一个滑动条让目标点沿直线 $z = 0.02$ m 移动，因此它既会穿过肩部周围的孔，也会越过外圆。）
#
# ## 真实 MuJoCo 机械臂给出的同一个圆环
#
# 文件 `models/planar_2link.xml` 为 MuJoCo 描述了这台机械臂：两个绕 $Y$ 轴的旋转关节，长 0.3 m 和 0.25 m 的连杆，末端有一个 `tip` site（标记点）。下面的滑块直接由模型生成（关节名称和范围来自 MJCF 文件；旋转关节以度显示）。机械臂经过的每个末端位置都会加入右侧的轨迹；`explore` 滑块让两个关节沿光栅路径扫描，你可以看着圆环逐渐被填满。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.workspace import mujoco_tip_trace

tracer = mujoco_tip_trace("planar_2link")
tracer.offline("explore", np.linspace(0, 399, 41), title="Sweep the joints: the tip trace fills the ring")
tracer

# %% [markdown]
# 轨迹只是一幅图；下面用数字验证同一结论：随机采样大量关节构型，向 MuJoCo 查询 `tip` site 的位置，再把最小和最大距离与两个半径比较。

# %%
import mujoco

from armbook.models import load, site_id

model, data = load("planar_2link")
tip = site_id(model, "tip")
rng = np.random.default_rng(4)
tips = []
for q in rng.uniform(-np.pi, np.pi, size=(20_000, 2)):
    data.qpos[:2] = q
    mujoco.mj_kinematics(model, data)
    tips.append(data.site_xpos[tip].copy())
tips = np.array(tips)
radii = np.hypot(tips[:, 0], tips[:, 2])
print(f"MuJoCo tip distance over {len(radii)} random q: min {radii.min():.6f} m, max {radii.max():.6f} m")
print(f"annulus from the link lengths:            [{r_min:.6f}, {r_max:.6f}] m")
print(f"gap left: {radii.min() - r_min:.1e} m to the inner circle, {r_max - radii.max():.1e} m to the outer one")
print(f"largest |y| of the tip (it should stay in the XZ plane): {np.abs(tips[:, 1]).max():.1e} m")

# %% [markdown]
# 每个样本都落在圆环内，而且样本几乎恰好触及内外两个圆，尽管伸直和折回的手臂各自只是一个构型（$q_2 = 0$ 和 $q_2 = \pm\pi$）。原因在于 $r(q_2)$ 的形状：由余弦定理 $r^2 = L_1^2 + L_2^2 + 2 L_1 L_2 \cos q_2$，而余弦在极值处是平坦的，所以一个与伸直位姿相差 $\delta$ 的样本只损失约 $\frac{L_1 L_2}{2 (L_1 + L_2)}\,\delta^2$ 的可达距离：

# %%
for delta in (0.1, 0.01, 0.001):
    lost = r_max - np.hypot(*fk_2link([0.0, delta], L1, L2))
    print(f"q2 = {delta:<6} rad short of stretched: {lost:.2e} m of reach lost "
          f"(estimate {L1 * L2 / (2 * r_max) * delta**2:.2e} m)")

# %% [markdown]
# 这个工作空间的边界很容易通过采样找到。但并非每台机械臂都如此：在关节限位切割工作空间的地方，边界来自限位的角点，6 轴机械臂那一章需要多得多的样本才能把它们描绘出来。
#
# ## 距离快速检查，以及它无法告诉你的事
#
# 对任何串联机械臂都有一个快速的初步检查：如果目标离基座比所有连杆首尾相接的总长还远，那么任何构型都到达不了它。对我们的机械臂：

# %%
base = np.zeros(2)
for p in [(0.6, 0.0), (0.4, 0.2), (0.02, 0.0)]:
    print(f"{str(p):>12}: {quick_distance_test(p, base, [L1, L2])}")

# %% [markdown]
# 这个检查只能证明*不*可达。通过检查仅仅意味着“未被排除”，仅此而已：
#
# * 点 $(0.02, 0)$ 能通过检查，但它位于孔内，而检查忽略了这个孔；
# * 关节限位会从圆环上切掉若干部分（真实的肘部无法折回整整半圈），所以环内的点仍可能到达不了；
# * 连杆之间或连杆与基座之间可能发生碰撞；
# * 对于 6 轴机械臂，关节之间的偏置使“连杆长度之和”只是一个上界，而且能到达某个*位置*并不意味着能以给定的*姿态*到达它。
#
# 所以应把它当作逆运动学求解之前的一道筛选，而绝不能当作求解必定成功的证明。
#
# ## 练习 4.1：它能到达哪些点？
#
# 这是原书章节的练习 1。一台二连杆机械臂的 $L_1 = 0.3$ m，$L_2 = 0.25$ m。点 $(0.4, 0.2)$、$(0.6, 0)$ 和 $(0.1, 0.05)$ 中哪些它能到达？按顺序把答案写成 `True`（可达）或 `False`，然后运行检查。下面的答案是一个不完全正确的初次猜测；检查程序会指出错在哪一个以及原因。修改答案后再运行一次该单元格。
#
# <details><summary>提示</summary>
#
# 对每个点计算 $r = \sqrt{x^2 + z^2}$，并与两个半径 $|L_1 - L_2| = 0.05$ m 和 $L_1 + L_2 = 0.55$ m 比较。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# $r = 0.447$、$0.600$ 和 $0.112$ m。只有第二个落在 $[0.05, 0.55]$ m 之外：
#
# ```python
# my_answers = [True, False, True]
# ```
#
# </details>

# %%
my_answers = [True, True, True]
print(check_exercise_4_1(my_answers))

# %% [markdown]
# ## 练习 4.2：两种肘部构型，以度为单位
#
# 同一台机械臂（$L_1 = 0.3$ m，$L_2 = 0.25$ m）要把末端放到 $(x, z) = (0.2, 0.35)$ m。按本书的约定（角度从 $+Z$ 量向 $+X$），求出两组肘部解 $(q_1, q_2)$，**以度为单位**。请用余弦定理推算（可以用计算器或 `np.arccos` 和 `np.arctan2`，但不能用 `ik_2link`）。下面的初次尝试求出了一种肘部构型，然后只是把 $q_2$ 的符号翻转作为另一种：检查程序会指出这样漏掉了什么。修改后再运行一次该单元格。
#
# <details><summary>提示</summary>
#
# $\cos q_2 = (r^2 - L_1^2 - L_2^2) / (2 L_1 L_2)$ 给出 $\pm q_2$。对*每一个*符号，$q_1 = \operatorname{atan2}(x, z) - \operatorname{atan2}(L_2 \sin q_2,\; L_1 + L_2 \cos q_2)$：修正项随 $q_2$ 改变符号，所以两个 $q_1$ 不同。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# $r^2 = 0.1625$ m²，$\cos q_2 = 0.0667$，$q_2 = \pm 86.18°$；$\operatorname{atan2}(0.2, 0.35) = 29.74°$，修正量为 $\pm 38.23°$（检查程序会打印这些步骤）：
#
# ```python
# x, z, L1, L2 = 0.2, 0.35, 0.3, 0.25
# q2 = np.arccos((x**2 + z**2 - L1**2 - L2**2) / (2 * L1 * L2))
# my_elbows = [np.degrees([np.arctan2(x, z) - np.arctan2(L2 * np.sin(s * q2), L1 + L2 * np.cos(s * q2)), s * q2])
#              for s in (1, -1)]          # 约为 (-8.48, 86.18) 和 (67.97, -86.18)
# ```
#
# </details>

# %%
my_elbows = [(-8.5, 86.2), (-8.5, -86.2)]
print(check_exercise_4_2(my_elbows))

# %% [markdown]
# ## 练习 4.3：三连杆机械臂的圆环
#
# 增加第三根连杆：一台平面机械臂，$L_1 = 0.3$ m，$L_2 = 0.45$ m，$L_3 = 0.1$ m，每个旋转关节都能自由转一整圈。它的工作空间的内半径和外半径 $(r_{min}, r_{max})$ 各是多少米？它究竟有没有孔？下面的初次尝试沿用了二连杆求孔的公式；修改后再运行一次该单元格。
#
# <details><summary>提示</summary>
#
# 外半径对应伸直的手臂。至于内半径，要问末端什么时候能一直回到肩部：各连杆必须能围成一个闭合多边形，而只有当某根连杆比其余所有连杆加起来还长时，这才做不到。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# $r_{max} = 0.3 + 0.45 + 0.1 = 0.85$ m。0.45 m 的连杆比另外两根加起来（0.4 m）还长，所以末端到不了肩部：$r_{min} = 0.45 - 0.4 = 0.05$ m。一般地，$r_{min} = \max(0,\; L_{longest} - \text{sum of the others})$（`annulus_radii_chain`）。
#
# ```python
# my_ring = (0.05, 0.85)
# ```
#
# </details>

# %%
my_ring = (0.15, 0.85)
print(check_exercise_4_3(my_ring))

# %% [markdown]
# ## 自我检测
#
# 1. 为什么 $L_1 = L_2$ 的二连杆机械臂的工作空间是一个完整的圆盘？
# 2. 有多少组肘部解能到达恰好*在*外圆上的点？为什么？
# 3. 一个目标通过了距离快速检查。说出逆运动学求解器仍可能失败的两个原因。
# 4. 为什么随机关节采样很少恰好落在外圆上？
#
# <details><summary>答案</summary>
#
# 1. 孔的半径为 $|L_1 - L_2| = 0$：把手臂折回，末端就回到肩部。
# 2. 一组：外圆要求手臂伸直，即 $q_2 = 0$，此时两种肘部构型（$q_2 > 0$ 和 $q_2 < 0$）合并为同一个构型。
# 3. 目标可能位于内侧的孔中，被关节限位切掉，被碰撞阻挡，或者位置可达但所要求的姿态不可达。
# 4. 外圆要求 $q_2 = 0$ 严格成立：这在关节空间中是一个测度为零的集合。
#
# </details>
#
# ## 小结
#
# * 工作空间是工具可到达位置的集合；对平面二连杆机械臂，它就是圆环 $|L_1 - L_2| \le r \le L_1 + L_2$。
# * 圆环内部有两个解（两种肘部构型）；在边界上二者合而为一；在外部则一个也没有，好的辅助函数会如实说明，而不是返回无意义的结果。
# * MuJoCo 中同一台机械臂的模型与此一致：它的末端从不离开这个圆环。
# * “比所有连杆首尾相接还远”能证明目标不可达；比这近则什么也证明不了。真实的机械臂还要考虑关节限位、碰撞和姿态，后续章节会结合 6 轴机械臂引入这些因素。
