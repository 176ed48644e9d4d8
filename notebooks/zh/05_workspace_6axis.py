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
# [English](../05_workspace_6axis.ipynb) · **中文**

# %% [markdown]
# # 5 · 6 轴机械臂的工作空间
#
# **学习目标。** 学完本章，你能够
#
# 1. 说出使真实机械臂的工作空间不只是一个圆环的四个因素：关节限位、连杆偏置、自碰撞和姿态；
# 2. 把数百万个关节构型送入批量正运动学，绘制 6 轴机械臂的工作空间，并读懂点云的切片；
# 3. 说明距离快速检查对这台机械臂有多紧，以及应该以哪个点为中心来做检查；
# 4. 说明为什么“没有样本落在这里”不等于“不可达”，以及地面和工具的姿态会去掉哪些部分。
#
# 第 4 章以一个圆环作结：平面内的两根连杆恰好能到达圆环 $|L_1 - L_2| \le r \le L_1 + L_2$。原书章节接着提醒，真实的 6 轴机械臂没有这么规整。它的工作空间被画成一个“变形的土豆”（deformed potato）：内部有空洞（关节限位禁止了某些角度），外缘参差不齐、呈锯齿状（不同的限位组合在那里交汇）。本章就来测量我们的机械臂是否真是这个样子。
#
# 所用的机械臂是 `models/arm6.xml`，按原书章节给出的参数搭建（0.26 m 的上臂，腕部中心位于肘部的 $(-0.28, 0, 0.03)$ m 处，以及下面列出的 J2 和 J3 的限位）；它**不是**制造商的 CAD 模型。原书没有给出的数值（底座高度、其余限位、工具长度）取的是合理的值，在模型文件中有说明。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import numpy as np

import armbook  # noqa: F401  (chooses the GL backend before mujoco is imported)
# Built on armbook.workspace6 (this chapter's concept module)
from armbook.exercises.ch05_workspace_6axis import check_exercise_5_1, check_exercise_5_2
from armbook.fk import KinematicChain, fk_mujoco
from armbook.models import load
from armbook.studies.ch05_workspace_6axis import angle_to_radial_deg, collision_flags
from armbook.workspace import quick_distance_test, reach_bound
from armbook.workspace6 import expected_in_limit_fraction, reach_statistics, sample_workspace

model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
for j in chain.joints:
    print(f"{j.name}: {np.degrees(j.lower):7.1f} .. {np.degrees(j.upper):6.1f} deg")

# %% [markdown]
# ## 工作空间为什么不是圆环
#
# 有四个因素把真实机械臂和第 4 章的两根小棍区分开来：
#
# * **关节限位。** 没有哪个关节能自由转动。在这台机械臂上，J2（肩部）的范围是 $-155°$ 到 $+67°$，J3（肘部）是 $-63°$ 到 $+193°$，这些是原书章节的数值。线缆、电机以及机械臂自身的形状决定了这些限位。
# * **连杆偏置。** 各连杆并不是一串排成直线的小棍：腕部中心偏离前臂的轴线 3 cm，其后还伸出一段 0.115 m 的工具。“连杆长度之和”必须从几何结构中读出来。
# * **自碰撞。** 机械臂可能折叠到自身或底座上，而且它立在地面上。
# * **姿态。** 到达某个*位置*，并不等于能以任务所需的工具朝向到达它。
#
# 先从几何结构入手，数据从模型中读取。肩部（J2 轴）离地 0.32 m，J1 轴穿过它，所以下面所有距离都从这一点量起。

# %%
bound = reach_bound(model, "end_effector")  # the shoulder and the fixed distances after it, read from the model
p_shoulder = bound.p_world
upper_arm, forearm, tool = bound.lengths
reach_radius = bound.radius
print(f"shoulder (J2 axis) at {p_shoulder} m")
print(f"upper arm {upper_arm:.3f} m + forearm |(-0.28, 0, 0.03)| = {forearm:.4f} m + tool {tool:.3f} m "
      f"= {reach_radius:.4f} m")

# %% [markdown]
# 这个和 0.6566 m 就是距离快速检查以肩部为球心的球的半径：任何构型都无法把工具放到比这更远的地方。
#
# ## 公平地对工作空间采样
#
# 这台机械臂的工作空间没有公式可循，所以我们把它测绘出来：随机抽取关节构型，用第 3 章正运动学的批量形式（`KinematicChain.fk_batch`，几秒钟内处理数百万个构型）计算每个构型的工具位置，然后观察这团点云。
#
# 我们想要两团点云：一团是带关节限位的真实机械臂，另一团是同一台机械臂但每个旋转关节都能转满一整圈；两者要*在关节空间中采样得一样密*，才能相互比较。因此我们让每个旋转关节在一整圈内均匀取值；若每个角度平移整数圈后都落在其关节范围之内，就称该构型“在限位内”。这样，限位内的构型在各关节范围内是均匀分布的，它们的工具位置是无限位点云的一个子集。落在限位内的比例是各关节范围占一整圈比例的乘积（能转一整圈或更多的关节接受任何角度）：约 31 %，所以 330 万次抽样能得到一百万多一点的限位内构型。

# %%
samples = sample_workspace(chain, 3_300_000, seed=5)
print(f"{samples.n:,} configurations without limits, {samples.n_limited:,} of them inside every joint range")
print(f"in-limit fraction {samples.n_limited / samples.n:.4f} "
      f"(expected from the ranges: {expected_in_limit_fraction(chain):.4f})")

# %% [markdown]
# 限位内的构型再经过一次批量正运动学计算，这次同时算出工具的姿态（后面要用）。两项检查保证数字可靠：两次正运动学计算结果一致，MuJoCo 自己的 `mj_kinematics` 在 200 个随机的限位内样本上也给出相同结果。

# %%
q_limited = samples.q_limited
p_limited, R_limited = chain.fk_batch(q_limited, with_rotation=True)
print(f"largest difference between the two FK passes: {np.abs(p_limited - samples.p_limited).max() < 1e-12} "
      "(below 1e-12 m)")
rng = np.random.default_rng(55)
worst = max(np.abs(fk_mujoco(model, data, chain, q_limited[k])[:3, 3] - p_limited[k]).max()
            for k in rng.choice(len(q_limited), 200, replace=False))
print(f"batched FK vs mj_kinematics on 200 samples: worst error below 1e-12 m: {worst < 1e-12}")

# %% [markdown]
# ## 可达距离：距离快速检查的球是紧的
#
# 有限位和无限位时，工具离肩部最远能到哪里？

# %%
stats_limited = reach_statistics(p_limited, p_shoulder, radius=reach_radius)
stats_free = reach_statistics(samples.p_world, p_shoulder, radius=reach_radius)
print("with limits:   ", stats_limited)
print("without limits:", stats_free)
print(f"sampled maximum reach falls {1e6 * (reach_radius - stats_limited.r_max):.0f} µm short of the bound "
      f"(with limits) and {1e6 * (reach_radius - stats_free.r_max):.0f} µm (without)")

# %% [markdown]
# 每个样本都落在球内（比例恰好为 1，理应如此），而最远的样本离球面只有几微米：这个上界是能达到的。把手臂伸直：转动肘部，直到前臂的偏置向量竖直朝上，$q_3 = \operatorname{atan2}(0.28, 0.03)$，再把腕部倾斜剩下的那个小角度，使工具沿这条直线延伸，$q_5 = 90° - q_3$。J2 = 0，且两个角度都在范围内：

# %%
q3 = np.arctan2(-model.body("link4").pos[0], model.body("link4").pos[2])
q_stretched = np.array([0.0, 0.0, q3, 0.0, np.pi / 2 - q3, 0.0])
p_top = chain.fk(q_stretched)[:3, 3]
print(f"q3 = {np.degrees(q3):.2f} deg, q5 = {np.degrees(np.pi / 2 - q3):.2f} deg -> tool at {p_top.round(4)} m")
print(f"distance from the shoulder {np.linalg.norm(p_top - p_shoulder):.6f} m = bound {reach_radius:.6f} m")

# %% [markdown]
# 所以，从肩部量起时，距离快速检查已经紧到球所能达到的极限。不过，从哪个点量起很重要。原书章节用*基座*的位置来写这个检查。如果从机械臂下方的地面量起，连杆长度之和要多出 0.32 m，检查就弱得多：地面上 0.9 m 远的一个点能通过检查，而机械臂沿地面连 0.6 m 都够不到。

# %%
p_floor_point = np.array([-0.9, 0.0, 0.0])
base = np.zeros(3)
print("from the floor origin:", quick_distance_test(p_floor_point, base, [p_shoulder[2], upper_arm, forearm, tool]))
print("from the shoulder:    ", quick_distance_test(p_floor_point, p_shoulder, [upper_arm, forearm, tool]))
on_floor = np.abs(p_limited[:, 2]) < 0.01
print(f"farthest in-limit sample within 1 cm of the floor: {np.hypot(*p_limited[on_floor, :2].T).max():.3f} m "
      f"from the J1 axis (the sphere allows {np.sqrt(reach_radius**2 - (p_shoulder[2] - 0.01)**2):.3f} m at z = 1 cm)")

# %% [markdown]
# 应当以前几根关节轴的交点（这里是肩部，因为 J1 和 J2 相交）作为检查的中心，并以它之后的连杆作为检查用的长度。
#
# ## 点云的切片
#
# 一百万个点很难直接看清，所以我们从点云中切出薄片，按 2 cm 的单元格计数：先是穿过机械臂的竖直平面，$|y| < 2$ cm，然后是肩部高度处的水平面，$|z - 0.32| < 2$ cm。颜色表示工具位置的概率密度（随机构型落入某个单元格的频繁程度，按体积计；空单元格为白色）。虚线圆是距离快速检查的球，灰线是地面，十字是肩部。

# %%
from armbook.demos.workspace6 import slice_pair_figure

slice_pair_figure(p_limited, samples.p_world, ("x", "z"), 0.0, 0.02, p_shoulder, reach_radius)

# %%
slice_pair_figure(p_limited, samples.p_world, ("x", "y"), p_shoulder[2], 0.02, p_shoulder, reach_radius)

# %% [markdown]
# 切片显示了什么：
#
# * **两团点云几乎都填满了整个球。** 密度变化很大，但那是采样造成的，与可达性无关：点沿竖直的 J1 轴堆积；无限位时，折叠的手臂又使点堆积在肩部周围。有限位点云内部零星的白点是恰好没有样本落入的单元格。
# * 有限位时，**肩部有一个小孔**（十字周围的白色区域）：肘部无法折回得足够多。这就是本章所说的内部空洞，直径只有几厘米。
# * **机械臂后方有一个缺口**（在 $+x$ 方向，在水平切片中最清楚）：J1 在 $\pm 170°$ 处停住，所以机械臂只能靠向后仰才能伸进身后那 20° 的空隙，而 J2 只允许向后仰到 $+67°$。
#
# 白色单元格是空洞，还是采样的空隙？小结之后的深入探讨会测量这一点：再多采 300 万个样本后，大多数这样的单元格都被填上了（**“没有样本落在这里”不等于“不可达”**），而限位只去掉了球体积的 0.24 %。只有 1.6 % 的方向比球面短了 1 cm 以上，原书章节所说的土豆形状出现在腕部中心，而不是工具上。

# %% [markdown]
# ## 姿态：可达，但并非任意朝向都可达
#
# 在工作空间的边缘附近，手臂必须几乎伸直，所以工具不能随意指向任何方向。按距离分成若干球壳，测量工具轴（工具坐标系的 $-x$）与背离肩部的径向之间的夹角：

# %%
tool_axis = -R_limited[:, :, 0]
angle = angle_to_radial_deg(p_limited, tool_axis, p_shoulder)
r_limited = np.linalg.norm(p_limited - p_shoulder, axis=1)
for lo, hi in [(0.1, 0.3), (0.3, 0.5), (0.5, 0.6), (0.6, 0.64), (0.64, 0.65), (0.65, reach_radius)]:
    shell = (r_limited >= lo) & (r_limited < hi)
    print(f"r in [{lo:.2f}, {hi:.3f}) m: {shell.sum():7,} samples, tool within {angle[shell].max():5.1f} deg "
          "of pointing straight outwards")

# %% [markdown]
# 在工作空间的中部，工具几乎可以指向任何方向（夹角可达约 180°，即甚至可以反指向肩部）。在最外侧的一厘米内，它必须指向与径向向外相差约 18° 以内的方向。能以*任意*姿态到达的那部分工作空间，即**灵活工作空间**（dexterous workspace），比可达工作空间小得多：边缘附近的目标可能在位置上可达，但在任务所要求的姿态下，逆运动学仍会失败。
#
# ## 自碰撞与地面
#
# 上面的样本都没有检查碰撞。MuJoCo 可以做到：设置每个构型，运行它的碰撞检测，看哪些几何体相互接触。这比批量正运动学慢得多，所以我们只检查前 20,000 个限位内样本。

# %%
flags = collision_flags(model, data, chain, q_limited[:20_000])
print(f"touching the floor: {flags.floor.mean():.1%}; touching itself or its pedestal: {flags.self_contact.mean():.1%}; "
      f"collision-free: {flags.free.mean():.1%}")
free_tool = p_limited[:20_000][flags.free]
print(f"collision-free tool heights: {free_tool[:, 2].min():.3f} .. {free_tool[:, 2].max():.3f} m")
cap = reach_radius - p_shoulder[2]
ball_volume = 4 / 3 * np.pi * reach_radius**3
print(f"the ball below the floor: {np.pi * cap**2 * (3 * reach_radius - cap) / 3 / ball_volume:.1%} of its volume")

# %% [markdown]
# 碰撞造成的损失远大于关节限位：所有限位内构型中约有五分之一会使某根连杆碰到地面、底座或另一根连杆，仅地面一项就切掉了球底部的六分之一。

# %% [markdown]
# ## 交互演示：切开工作空间
#
# 这个演示用上了现有的全部限位内样本：上面的一百万个，加上直接在关节范围内抽取的另外 300 万个。

# %%
q_confirm = chain.sample_q(3_000_000, np.random.default_rng(50))  # uniform within the joint ranges
p_confirm = chain.fk_batch(q_confirm)
q_limited_all, p_limited_all = np.vstack([q_limited, q_confirm]), np.vstack([p_limited, p_confirm])
print(f"{len(p_limited_all):,} in-limit samples for the maps")

# %% [markdown]
# 移动 `slice at` 让薄片扫过点云；`plane` 选择竖直（XZ）或水平（XY）薄片；`arm` 显示有限位或无限位时的密度，或者两者的对比：灰色表示两种手臂都能到达，红色表示只有无限位的手臂能到达（至少 5 个样本，有限位时一个也没有），橙色的含义相同但样本太少、无法确定，蓝色表示只有受限的手臂能到达（采样噪声）。右侧是真实机械臂处于薄片内到达最远的那个采样位姿（红色星号和红色小球）。为 HTML 版书籍预先渲染的两个滑动条，分别让竖直薄片沿 $y$、水平薄片沿 $z$ 扫过。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.workspace6 import slice_explorer

explorer = slice_explorer(p_limited_all, q_limited_all, samples.p_world, p_shoulder, reach_radius, half_width=0.02,
                          min_count=5, mode="compare")
explorer.offline("slice", np.linspace(-0.60, 0.60, 21), title="Slide the vertical (XZ) slab through y")
explorer.controls["plane"].value = "xy"
explorer.offline("slice", np.linspace(-0.30, 0.90, 21), title="Slide the horizontal (XY) slab through z")
explorer.controls["plane"].value = "xz"
explorer

# %% [markdown]
# ## 练习 5.1：加长机械臂的可达距离
#
# arm6 的一个加长变体保留了 0.26 m 的上臂，肩部仍离地 0.32 m，但它的腕部中心位于肘部的 $(-0.32, 0, 0.04)$ m 处，工具伸出腕部中心 0.14 m。求 (a) 以肩部为球心的距离快速检查球的半径 $R$，以及 (b) 工具所能到达的最高点离地的高度 $z_{top}$（和上面一样，伸直的位姿在关节范围之内），单位都是米。下面的初次尝试把看得见的数字直接加了起来；修改后再运行一次该单元格。
#
# <details><summary>提示</summary>
#
# 肩部之后的距离依次是上臂、肘部到腕部偏置向量的*长度*，以及工具。球心在肩部，而不在地面。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# $R = 0.26 + \sqrt{0.32^2 + 0.04^2} + 0.14 = 0.26 + 0.3225 + 0.14 = 0.7225$ m；竖直向上伸直时，工具位于 $z_{top} = 0.32 + R = 1.0425$ m（检查程序会打印这两个求和）：
#
# ```python
# my_reach = (0.7225, 1.0425)
# ```
#
# </details>

# %%
my_reach = (0.26 + 0.32 + 0.14, 0.32 + 0.26 + 0.32 + 0.14)
print(check_exercise_5_1(my_reach))

# %% [markdown]
# ## 练习 5.2：有多少抽样落在限位内？
#
# 这台机械臂的一个低成本变体的关节范围是：J1 $\pm 150°$，J2 $-90°..+90°$，J3 $-60°..+180°$，J4 $\pm 200°$，J5 $\pm 120°$，J6 $\pm 360°$。像本章那样让每个旋转关节在一整圈内均匀取值，抽样中有多大比例（0 到 1 之间的小数）同时落在全部六个范围内？检查程序还会在 200,000 次抽样上实际数一数。下面的初次尝试把每个关节的范围都除以了 360°；修改后再运行一次该单元格。
#
# <details><summary>提示</summary>
#
# 各关节是独立抽取的，所以各自的比例相乘。范围超过一整圈的关节，它的比例是多少？
#
# </details>
#
# <details><summary>参考答案</summary>
#
# 能转一整圈或更多的关节接受任何角度：它的因子是 1，而不是 span / 360°。所以比例为 $\frac{300}{360} \cdot \frac{180}{360} \cdot \frac{240}{360} \cdot 1 \cdot \frac{240}{360} \cdot 1 = 0.1852$（`expected_in_limit_fraction`）：
#
# ```python
# my_share = 300 / 360 * 180 / 360 * 240 / 360 * 1 * 240 / 360 * 1
# ```
#
# </details>

# %%
my_share = 300 / 360 * 180 / 360 * 240 / 360 * 400 / 360 * 240 / 360 * 720 / 360
print(check_exercise_5_2(my_share))

# %% [markdown]
# ## 自我检测
#
# 1. 为什么采样得到的最大可达距离绝不会超过距离快速检查的上界？为什么在这台机械臂上它又如此接近这个上界？
# 2. 切片中某个 2 cm 的单元格是白色的，而它周围的单元格都有点。它是空洞吗？你会怎样查明？
# 3. 为什么从机械臂下方地面量起的距离快速检查，比从肩部量起的弱得多？
# 4. 一个离肩部 0.60 m 的目标通过了距离快速检查。说出它的逆运动学求解在这台机械臂上仍可能失败的两个原因。
# 5. 对这台机械臂来说，哪一项让它损失的工作空间更多：关节限位，还是与地面的碰撞？
#
# <details><summary>答案</summary>
#
# 1. 这个上界就是三角不等式：工具离肩部永远不会比所有连杆首尾相接的总长更远。它几乎能被达到，是因为伸直的位姿（J3 ≈ 84°，J5 ≈ 6°）在限位之内，而且在伸直位姿附近可达距离只按二次方减小，所以许多随机样本都落在它附近。
# 2. 多半不是：“没有样本落在这里”不等于“不可达”。在关节范围内再抽取更多构型，看它们是否会落进去（第一个深入探讨就对每个这样的单元格做了这件事：其中大多数都被填上了）。
# 3. 以地面上的点为球心的球还必须容纳 0.32 m 的底座，所以半径增大到 0.977 m，球内包含地面上 0.9 m 远、机械臂够不到的点；而以肩部为球心时，这个球就是真正的外边界。
# 4. 它可能位于机械臂后方的凹槽里（J1 的空隙），或在地面以下；机械臂在那里可能与自身碰撞；或者它在位置上可达，却无法以要求的姿态到达（在边缘附近，工具必须几乎径直指向外侧）。
# 5. 碰撞：约五分之一的限位内构型会碰到地面、底座或另一根连杆，地面还切掉了球的约六分之一；而关节限位只去掉了工具点体积的远不到百分之一（第一个深入探讨）。
#
# </details>
#
# ## 小结
#
# * 6 轴机械臂的工作空间没有解析表达式；要通过采样构型、用批量正运动学计算来测绘它，然后对点云做切片。
# * 只有当两个工作空间在关节空间中采样得一样密时才能比较它们；把采样稀疏的单元格当作“未知”，而不是空洞：“从未采到”不等于“不可达”。
# * 对这台机械臂（按原书章节的参数搭建，而非制造商的 CAD 模型），以肩部为球心、半径 0.2600 + 0.2816 + 0.115 = 0.6566 m 的距离快速检查球，几乎处处都是真正的外边界；若从地面量起，这个检查就弱得多。
# * 关节限位对工具点的影响很小：肩部的一个小孔、机械臂后方的一道凹槽、一个被压平的底部。与地面的碰撞以及边缘附近工具所必须采取的姿态，对机械臂的限制要大得多。
# * “带空洞、边缘参差不齐的变形土豆”作为一般性的提醒是中肯的；在这台机械臂上，工具的“土豆”是一个被地面切开、带有几处凹痕的球，真正的土豆是腕部中心的工作空间（最后一个深入探讨）。

# %% [markdown]
# ## 深入探讨：体素，以及如何区分空洞与采样空隙
#
# *本章关于空洞的结论是怎样测得的：体素计数、它的偏差，以及用更多样本的第二次检验。本书其余部分不依赖于这部分内容。*
#
# 把整团点云放进 2 cm 的立方体（体素）中，数一数每种手臂能到达哪些立方体。有两点需要注意。第一，用体素估计体积会产生两个方向的偏差：边缘上的立方体虽然只有一部分在内部，却按整个计入；而边缘附近采样稀疏的立方体又可能被漏掉。第二，两团点云的大小并不相同。无限位的手臂是一个完美的检验标准：它可以把伸直的手臂指向任何方向，所以它的工作空间就是整个实心球，其体积和体素数我们都确切知道。

# %%
from armbook.studies.ch05_workspace_6axis import ball_voxel_count
from armbook.workspace6 import hole_report, occupancy

voxel = 0.02
occ_limited = occupancy(p_limited, voxel)
occ_free = occupancy(samples.p_world, voxel)
ball_cells = ball_voxel_count(p_shoulder, reach_radius, voxel)
print(f"ball of radius {reach_radius:.4f} m: {ball_volume:.3f} m³; it touches {ball_cells:,} voxels "
      f"({ball_cells * voxel**3:.3f} m³)")
print(f"without limits: {occ_free.n_cells:,} voxels, {occ_free.volume:.3f} m³ "
      f"({occ_free.n_cells / ball_cells:.1%} of the ball's voxels found)")
print(f"with limits:    {occ_limited.n_cells:,} voxels, {occ_limited.volume:.3f} m³")
print(f"voxel volume lost to the limits: {1 - occ_limited.volume / occ_free.volume:.1%}")

# %% [markdown]
# 按这种计数，限位使体积减少了 3.6 %。这是高估的：有限位点云的点数只有约三分之一，所以会漏掉更多采样稀疏的边缘立方体。（相反的错误也同样容易犯：给两种手臂*相同数量*的样本，那么真实机械臂每弧度的采样密度约为三倍，看起来就会比无限位的手臂填满更多立方体，而这是不可能的。）

# %%
occ_same_count = occupancy(samples.p_world[: samples.n_limited], voxel)
print(f"{samples.n_limited:,} samples each: with limits {occ_limited.n_cells:,} voxels, "
      f"without limits {occ_same_count.n_cells:,} voxels")

# %% [markdown]
# 回到公平的比较。如果无限位的手臂至少有 `min_count` 次落入某个体素，而受限的手臂一次也没有，这个体素就是*候选*空洞（`hole_report`）。候选空洞是真正的空洞，还是真实机械臂只在少见位姿下才能到达的地方？再仔细看看：为演示而直接在关节范围内抽取的 3,000,000 个构型，同样也落不进真正的空洞。

# %%
occ_limited_all = occupancy(p_limited_all, voxel)
for min_count in (1, 5, 20):
    candidates = hole_report(occ_limited, occ_free, min_count)
    confirmed = hole_report(occ_limited_all, occ_free, min_count)
    print(f"voxels reached >= {min_count:2d} times without limits: {candidates.n_considered:7,}; "
          f"candidate holes {candidates.n_holes:5,}; still empty after the extra samples {confirmed.n_holes:5,}")

# %% [markdown]
# 大多数候选者根本不是空洞：真实机械臂确实能到达它们，只是很少到达，所以最初的一百万个样本错过了它们。这正是采样工作空间的普遍教训：“没有样本落在这里”不等于“不可达”。经受住第二次检验的，在无限位手臂至少进入 5 次的体素中计数如下：

# %%
holes = hole_report(occ_limited_all, occ_free, 5)
centres = occ_free.centres(holes.hole_codes)
d = centres - p_shoulder
r_holes = np.linalg.norm(d, axis=1)
elevation_deg = np.degrees(np.arcsin(d[:, 2] / r_holes))
azimuth_deg = np.degrees(np.arctan2(d[:, 1], d[:, 0]))
regions = {"around the shoulder (r < 0.1 m)": r_holes < 0.1}
regions["at the bottom (more than 60 deg below the shoulder)"] = (r_holes >= 0.1) & (elevation_deg < -60)
regions["behind the arm, in J1's gap (azimuth within 15 deg of +x)"] = ((r_holes >= 0.1) & (elevation_deg >= -60)
                                                                      & (np.abs(azimuth_deg) < 15))
regions["anywhere else"] = ~np.any(list(regions.values()), axis=0)
for name, mask in regions.items():
    print(f"{mask.sum():4d} voxels {name}")
print(f"total {holes.n_holes} voxels = {holes.volume_holes:.4f} m³ = {holes.volume_holes / ball_volume:.2%} of the ball")

# %% [markdown]
# 用上全部限位内样本，把同样的比较画成图，配色与演示相同：灰色表示两种手臂都能到达，红色表示只有无限位的手臂能到达（该单元格至少有 5 个样本，有限位时一个也没有），浅橙色表示只有它能到达但样本太少、无法确定，蓝色表示只有受限的手臂能到达（无限位点云边缘处的采样噪声，现在它的点数比有限位点云还少）。

# %%
from armbook.demos.workspace6 import difference_figure

difference_figure(p_limited_all, samples.p_world, [(("x", "z"), 0.0), (("x", "y"), p_shoulder[2])], 0.02,
                  p_shoulder, reach_radius, min_count=5)

# %% [markdown]
# 三处地方，都很小：肩部周围的孔；肩部正下方球的底部，J2 的 $-155°$ 限位使上臂无法竖直朝下；以及机械臂后方的外缘。两团点云在外缘处的采样都很稀疏，所以那里大多显示为橙色；下一个深入探讨会直接考察它。

# %% [markdown]
# ## 深入探讨：边界是否参差不齐？
#
# *逐个方向地看，工具工作空间的外缘在哪里偏离了球面。本书其余部分不依赖于这部分内容。*
#
# 对从肩部出发的每个方向（2,592 个立体角相等的单元格），取最远的样本（全部 400 万个限位内样本，以及 330 万个无限位样本），看它离球面差多远。无限位时，这个差距只是采样噪声；有限位时，它显示出外缘在哪里有凹痕。

# %%
from armbook.studies.ch05_workspace_6axis import reach_by_direction

by_direction_limited = reach_by_direction(p_limited_all, p_shoulder, n_elevation=36, n_azimuth=72)
by_direction_free = reach_by_direction(samples.p_world, p_shoulder, n_elevation=36, n_azimuth=72)
for name, reach in (("with limits", by_direction_limited), ("without limits", by_direction_free)):
    short_mm = 1000 * (reach_radius - reach.r_max)
    print(f"{name:>14}: {np.mean(short_mm > 10):.1%} of directions fall > 1 cm short, "
          f"deepest {short_mm.max():.0f} mm, median {np.median(short_mm):.1f} mm")
i, j = np.unravel_index(np.argmax(reach_radius - by_direction_limited.r_max), by_direction_limited.r_max.shape)
azimuth = np.degrees(by_direction_limited.azimuth_edges[j:j + 2].mean())
elevation = np.degrees(np.arcsin(by_direction_limited.sin_elevation_edges[i:i + 2].mean()))
print(f"deepest dent at azimuth {azimuth:.1f} deg, elevation {elevation:.1f} deg from the shoulder")
bottom_row = 1000 * (reach_radius - by_direction_limited.r_max[0])
print(f"directions more than {-np.degrees(np.arcsin(by_direction_limited.sin_elevation_edges[1])):.0f} deg below "
      f"the shoulder: median shortfall {np.median(bottom_row):.0f} mm with limits, "
      f"{np.median(1000 * (reach_radius - by_direction_free.r_max[0])):.0f} mm without")

# %%
from armbook.demos.workspace6 import direction_figure

direction_figure(by_direction_limited, by_direction_free, reach_radius)

# %% [markdown]
# 答案是：几乎没有。这台机械臂工具点的外边界几乎处处都是光滑的球面。限位只在两处使它凹陷：机械臂后方一道窄窄的竖直凹槽（方位角接近 0°，即 J1 的空隙），深达约 5 cm；以及最底部一处浅浅的压平（J2 的 $-155°$）。这些凹痕所在之处，边界是由限位的角点而不是由伸直的手臂形成的，这正是原书所说的锯齿的含义；在这台机械臂上这样的地方很少，因为几乎在每个方向上，伸直的手臂都在限位之内。

# %% [markdown]
# ## 深入探讨：腕部中心，土豆所在之处
#
# *考察腕部中心而不是工具的工作空间，以及工具为什么会掩盖空洞。本书其余部分不依赖于这部分内容。*
#
# 工具掩盖了很多东西。腕部中心是 J4、J5 和 J6 的交点（body `link4` 的原点），只取决于 J1 到 J3。腕部中心处没有 site（标记点）。工具所在的 body `link6` 的原点也在那里，所以我们取到工具 site 的运动链，改为在其 body 的原点处结束（`body_origin_chain`）。两项检查：MuJoCo 给出的 `link4` 位置，以及把工具位置沿工具坐标系中的工具偏置退回去的结果，$p_{wc} = p_{tool} - R_{world,tool}\,p_{link6,tool}$（`body_point_from_site`）。

# %%
from armbook.studies.ch05_workspace_6axis import body_origin_chain, body_point_from_site

wrist_chain = body_origin_chain(chain)
p_wrist_free = wrist_chain.fk_batch(samples.q, check_limits=False)
p_wrist = p_wrist_free[samples.in_limits]
fk_mujoco(model, data, chain, q_limited[0])
print(f"wrist centre equals MuJoCo's link4 position: {np.abs(data.xpos[model.body('link4').id] - p_wrist[0]).max() < 1e-12}")
print(f"... and the tool position minus the tool offset: "
      f"{np.abs(body_point_from_site(chain, p_limited, R_limited) - p_wrist).max() < 1e-12}")
wrist_limited = reach_statistics(p_wrist, p_shoulder)
wrist_free = reach_statistics(p_wrist_free, p_shoulder)
print("wrist centre with limits:   ", wrist_limited)
print("wrist centre without limits:", wrist_free)

# %% [markdown]
# 无限位时，腕部中心填满一个球壳，从 $|0.26 - 0.2816| = 0.022$ m（肘部完全折叠）到 $0.26 + 0.2816 = 0.542$ m。有限位时肘部无法完全折叠（那需要 $q_3 \approx -96°$，低于 J3 的 $-63°$），所以腕部中心离肩部的距离不会小于肘部处于限位时所允许的值。$q_3 = -63°$ 时的肩部–肘部–腕部三角形给出了这个距离：

# %%
def wrist_distance(q3):
    """|p_wc - p_shoulder| as a function of the elbow angle q3 (rad), J1 = J2 = 0."""
    c, s = np.cos(q3), np.sin(q3)
    x, _, z = model.body("link4").pos
    return np.hypot(c * x + s * z, upper_arm - s * x + c * z)


q3_folded = np.arctan2(-model.body("link4").pos[0], model.body("link4").pos[2]) - np.pi
print(f"fully folded elbow: q3 = {np.degrees(q3_folded):.1f} deg, wrist distance {wrist_distance(q3_folded):.4f} m")
print(f"wrist distance at J3's limits: {wrist_distance(chain.lower[2]):.4f} m (at -63 deg), "
      f"{wrist_distance(chain.upper[2]):.4f} m (at +193 deg)")
print(f"tool's closest approach expected = {wrist_distance(chain.lower[2]):.4f} - {tool:.3f} = "
      f"{wrist_distance(chain.lower[2]) - tool:.4f} m; sampled {stats_limited.r_min:.4f} m")

# %%
from armbook.demos.workspace6 import wrist_figure

wrist_figure(p_wrist, p_wrist_free, 0.02, p_shoulder,
             {"inner, with limits": wrist_distance(chain.lower[2]), "outer": upper_arm + forearm})

# %% [markdown]
# 这就是原书所说的变形土豆。在穿过机械臂的竖直平面内，有限位时腕部中心的工作空间在肩部周围有一个半径 0.156 m 的空洞，在肩部后下方还有一大块边缘参差不齐的缺口：这个平面正好穿过 J1 的空隙，机械臂在那里只能向后仰（J2 最多到 $+67°$）并弯曲肘部。与工具相同的体素计数，并以额外的样本作为第二次检验：

# %%
occ_wrist_free = occupancy(p_wrist_free, voxel)
occ_wrist_all = occupancy(np.vstack([p_wrist, wrist_chain.fk_batch(q_confirm)]), voxel)
wrist_holes = hole_report(occ_wrist_all, occ_wrist_free, 5)
inner_ball = 4 / 3 * np.pi * (wrist_distance(chain.lower[2]) ** 3 - wrist_distance(q3_folded) ** 3)
print(f"wrist centre without limits: {occ_wrist_free.volume:.3f} m³ of voxels; confirmed holes "
      f"{wrist_holes.volume_holes:.4f} m³ ({wrist_holes.fraction_lost:.1%})")
print(f"of which the inner ball between {wrist_distance(q3_folded):.3f} and {wrist_distance(chain.lower[2]):.3f} m "
      f"accounts for about {inner_ball:.4f} m³")

# %% [markdown]
# 所以限位去掉了腕部中心工作空间的约 4 %：其中一半多一点是内部空洞，其余是机械臂后方的缺口。工具点几乎把这些全部掩盖了：0.115 m 的工具可以转回指向肩部（J5 可达 $\pm 135°$），也可以侧向伸出 J1 的空隙，于是工具把腕部的空洞又填了回去。剩下的是肩部约 4 cm 的孔（正如两个半径之差所预言的），以及边缘处浅浅的凹痕。
