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
# [English](../03_forward_kinematics.ipynb) · **中文**

# %% [markdown]
# # 3 · 正运动学
#
# **学习目标。** 学完本章，你能够
#
# 1. 说明正运动学和逆运动学各自的输入和输出，以及为什么 FK 恰好只有一个解；
# 2. 用三角函数和变换两种方法计算平面二连杆机械臂的末端位置，并用 MuJoCo 验证；
# 3. 读懂 Denavit–Hartenberg 参数表（标准或改进型）以及它前后的两个固定变换，并亲手把六轴机械臂的 FK 写成变换的乘积；
# 4. 识别 MuJoCo 的过期结果（“忘了调用 `mj_forward`”这一 bug），并知道如何修复。
#
# **正运动学**（forward kinematics，FK）从关节走向工具：给定每个关节值 $q$，工具在哪里、朝向如何？答案是一串刚体变换的乘积：每根连杆一个固定偏移和一个关节运动，从基座向外依次相乘。矩阵乘积总是存在且唯一，所以每个关节向量都对应**恰好一个**工具位姿，计算代价低，而且从不失败。
#
# **逆运动学**（inverse kinematics，IK）方向相反：哪些关节值能给出想要的工具位姿？答案可能**不存在**（目标在工作空间之外）；对于二连杆机械臂圆环内的一点有**两个**（肘部向上和肘部向下，第 4 章会把两者都画出来）；对于我们的六轴机械臂最多有八个；在奇异位形处则有无穷多个。后面各章在本章的基础上构建 IK：每种 IK 方法都要一次又一次地调用 FK，看看离目标还有多远。

# %%
from armbook.language import set_language

set_language("zh")

# %%
import armbook  # noqa: F401  (sets up headless rendering before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.fk, armbook.planar, armbook.dh (this chapter's concept modules)
from armbook.dh import (
    ModifiedDHRow,
    ModifiedDHTable,
    dh_table_from_model,
    fk_dh_world,
    fk_modified_dh_world,
    modified_dh_table,
)
from armbook.exercises.ch03_forward_kinematics import (
    EXERCISE_3_2,
    EXERCISE_3_3,
    check_exercise_3_1,
    check_exercise_3_2,
    check_exercise_3_3,
    compare_fk,
)
from armbook.fk import KinematicChain, fk_mujoco
from armbook.frames import invert_transform, make_transform, transform_point  # noqa: F401  (invert_transform: for Exercise 3.3)
from armbook.jacobian import site_jacobian
from armbook.models import body_id, load, site_id
from armbook.planar import fk_2link
from armbook.so3 import rot_x, rot_y, rot_z

# %% [markdown]
# ## 一个构型，三种算法
#
# 例子：一个 $L_1 = L_2 = 0.3$ m 的平面二连杆机械臂，处于 $q = (45°, -30°)$。与本书其他地方一样，它在 $XZ$ 平面内运动，两个旋转关节都绕 $+Y$ 转动，角度从竖直向上（$+Z$）量向 $+X$。
#
# **1. 三角函数。** 连杆 1 指向角度 $q_1$；连杆 2 由连杆 1 带动，所以它指向 $q_1 + q_2$。把两根连杆的向量相加：
#
# $$x = L_1 \sin q_1 + L_2 \sin(q_1 + q_2), \qquad z = L_1 \cos q_1 + L_2 \cos(q_1 + q_2).$$

# %%
L1 = L2 = 0.3
q = np.radians([45.0, -30.0])
tip_formula = fk_2link(q, L1, L2)
link1 = L1 * np.array([np.sin(q[0]), np.cos(q[0])])
link2 = L2 * np.array([np.sin(q[0] + q[1]), np.cos(q[0] + q[1])])
print(f"link 1 contributes (x, z) = ({link1[0]:.4f}, {link1[1]:.4f}) m")
print(f"link 2 contributes (x, z) = ({link2[0]:.4f}, {link2[1]:.4f}) m")
print(f"tip by the formula:         ({tip_formula[0]:.4f}, {tip_formula[1]:.4f}) m")

# %% [markdown]
# **2. 齐次变换的乘积。** 沿着机械臂走一遍：绕 $Y$ 转 $q_1$，沿连杆自身的 $+Z$ 移动 $L_1$，再转 $q_2$，再移动 $L_2$。每一步都是一个 4×4 变换，末端就是最后一个坐标系的原点：
#
# $$T_{\text{world,tip}} = R_y(q_1)\, \mathrm{Trans}_z(L_1)\, R_y(q_2)\, \mathrm{Trans}_z(L_2).$$
#
# 平移排在旋转*之后*，所以它沿着转过之后的连杆方向进行；和角的正弦由矩阵乘法自动算出。

# %%
def turn(angle):
    return make_transform(rot_y(angle), np.zeros(3))


def along_z(length):
    return make_transform(np.eye(3), [0.0, 0.0, length])


T_world_tip = turn(q[0]) @ along_z(L1) @ turn(q[1]) @ along_z(L2)
tip_transforms = transform_point(T_world_tip, np.zeros(3))[[0, 2]]
print(f"tip by transforms:  ({tip_transforms[0]:.4f}, {tip_transforms[1]:.4f}) m")

# %% [markdown]
# **3. MuJoCo。** 本书的 `planar_2link` 模型前臂长 0.25 m，所以我们改用 `planar_3link`，它的前两根连杆各长 0.3 m（见下方输出）。其 body `link2` 的原点是第二根连杆的末端，也就是第三个关节所在之处：无论 $q_3$ 取何值，它都是我们这个二连杆机械臂的末端（该单元格也验证了这一点）。

# %%
model3, data3 = load("planar_3link")
print("link offsets in the model:", model3.body("link1").pos, model3.body("link2").pos, "m")
end_of_link2 = body_id(model3, "link2")
for q3 in (0.0, 1.0):
    data3.qpos[:] = [q[0], q[1], q3]
    mujoco.mj_kinematics(model3, data3)
    tip_mujoco = data3.xpos[end_of_link2][[0, 2]]
    print(f"q3 = {q3}: tip by MuJoCo ({tip_mujoco[0]:.4f}, {tip_mujoco[1]:.4f}) m")

# %%
results = np.array([tip_formula, tip_transforms, tip_mujoco])
print(f"(x, z) = ({tip_formula[0]:.4f}, {tip_formula[1]:.4f}) m by all three methods")
print(f"largest disagreement between them: {np.abs(results - results[0]).max():.1e} m")
# The source chapter rounds each contribution to 4 decimals before adding; that moves x by 1e-4 m:
rounded_parts = link1.round(4) + link2.round(4)
print(f"sum of the rounded contributions: ({rounded_parts[0]:.4f}, {rounded_parts[1]:.4f}) m")
print(f"exact sum, then rounded:          ({tip_formula[0]:.4f}, {tip_formula[1]:.4f}) m")

# %% [markdown]
# ## 实时演示：两根连杆的向量
#
# 拖动 `q1` 和 `q2`。蓝色箭头是连杆 1 的贡献，绿色箭头是连杆 2 的贡献；末端是两者之和，读数中分别用公式和变换计算。只拖动 `q1`：连杆 2 的箭头也会转动，因为它的方向是 $q_1 + q_2$。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.fk import two_link_fk

two_link = two_link_fk(L1, L2, q_deg=(45.0, -30.0))
two_link.offline("q1", np.linspace(-90, 90, 25), title="Turn the shoulder q1 (q2 = -30°)")
two_link.offline("q2", np.linspace(-150, 150, 25), title="Bend the elbow q2 (q1 = 45°)")
two_link


# %% [markdown]
# ## 练习 3.1：手算二连杆的末端位置
#
# 这是原章节的练习 2。一个平面二连杆机械臂的 $L_1 = L_2 = 0.3$ m；在 $q = (45°, -30°)$ 时，它的末端 $(x, z)$ 在哪里？不看上文，在纸上算出来：先算连杆 1 的末端，再算连杆 2 的贡献，最后求和。单元格中预存的是一次典型的初次尝试，检查器会指出错在哪里：填入你的答案（m），然后重新运行该单元格。
#
# <details><summary>提示</summary>
#
# 连杆 2 由连杆 1 带动：在世界坐标系中它指向 $q_1 + q_2$，而不是 $q_2$。角度从 $+Z$ 量向 $+X$，所以 $x$ 用正弦，$z$ 用余弦。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# 连杆 1：$0.3\,(\sin 45°, \cos 45°) = (0.2121, 0.2121)$ m。连杆 2 指向 $45° - 30° = 15°$：$0.3\,(\sin 15°, \cos 15°) = (0.0776, 0.2898)$ m。末端是两者之和，$(0.2898, 0.5019)$ m（把舍入后的两部分相加得到 $x = 0.2897$，与原章节所写一致；两者都算对）。
#
# ```python
# my_answer = fk_2link(np.radians([45.0, -30.0]), 0.3, 0.3)
# ```
#
# </details>

# %%
my_answer = (0.0621, 0.4719)
print(check_exercise_3_1(my_answer))

# %% [markdown]
# ## 六轴机械臂：同样的乘积，做六次
#
# 对 `arm6` 来说，做法完全相同。从世界坐标系走到工具 site（标记点）`end_effector`；对每个 body，先乘上它相对父 body 的固定偏移（来自 MJCF 模型文件），再乘上它的关节绕关节轴的旋转：
#
# $$T_{\text{world,tool}}(q) = \prod_{k=1}^{6} \big[\, T(p_k)\, \mathrm{Rot}(\hat a_k, q_k) \,\big]\; T_{\text{link6,tool}} .$$
#
# `armbook.fk.KinematicChain.from_model` 从模型中读出这些偏移和轴，它的 `fk(q)` 把它们乘起来；MuJoCo 的 `mj_kinematics` 在内部执行同样的递推，`armbook.fk.fk_mujoco` 则直接调用它。下面介绍第三种经典方法。
#
# ## Denavit–Hartenberg 参数
#
# **DH 参数**（DH parameters）用四个数描述每根连杆，而不必给出完整的偏移和轴。坐标系 $i-1$ 的放置方式使其 $z$ 轴*就是*关节 $i$ 的轴；于是一个标准变换就能把坐标系 $i-1$ 变到坐标系 $i$：
#
# $$T_{i-1,i} = \mathrm{Rot}_z(\theta_i)\; \mathrm{Trans}_z(d_i)\; \mathrm{Trans}_x(a_i)\; \mathrm{Rot}_x(\alpha_i)$$
#
# | 参数 | 含义 | 对旋转关节 |
# |---|---|---|
# | $a_i$ | 轴 $z_{i-1}$ 与 $z_i$ 之间沿其公垂线 $x_i$ 的距离 | 固定 |
# | $\alpha_i$ | 绕 $x_i$ 从 $z_{i-1}$ 转到 $z_i$ 的角度 | 固定 |
# | $d_i$ | 沿 $z_{i-1}$ 从坐标系 $i-1$ 的原点到公垂线的偏移 | 固定 |
# | $\theta_i$ | 绕 $z_{i-1}$ 从 $x_{i-1}$ 转到 $x_i$ 的角度 | $q_i$ + 一个固定偏置 |
#
# 原章节给出了一张“典型”的六轴参数表，其中 $\alpha = 90°, 0, 0, -90°, 90°, 0$：那只是这类表的*样子*。真实的数值取决于每根轴的位置和指向，也取决于一些约定上的选择（坐标系 0 放在哪里，两轴相交时 $x$ 轴指向哪边）。`armbook.dh.dh_table_from_model` 根据 `arm6.xml` 中 $q = 0$ 时的关节轴推导出我们这台机械臂的参数表（J1 绕 $Z$，J2 和 J3 绕 $Y$，J4 绕 $X$，J5 绕 $Y$，J6 绕 $X$）：

# %%
model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
table = dh_table_from_model(model, "end_effector")
print(table)
print("link offsets in arm6.xml: link3", model.body("link3").pos, "m, link4", model.body("link4").pos, "m")

# %% [markdown]
# 逐行对照模型文件来看：
#
# * **J1 → J2**：竖直的 J1 轴与水平的 J2 轴垂直相交：$a_1 = 0$，$\alpha_1 = 90°$，$d_1$ 是从底座顶面到肩部轴线的高度。
# * **J2 → J3**：两轴平行（都绕 $Y$）。$a_2$ 是上臂长度。它们的公垂线竖直向上，而 $x_1$ 指向前方，因此有 90° 的 $\theta$ 偏置。
# * **J3 → J4**：俯仰轴 J3 与滚转轴 J4 不相交：J4 比肘部轴线高 0.03 m（即 `link4` 的偏移），这就成了 $a_3$；两轴互相垂直，$\alpha_3 = -90°$。我们的机械臂在这里与“典型”形状不同。
# * **J4 → J5**：前臂。J4 指向 $+X$，而前臂伸向 $-X$，所以腕部中心沿 $z_3$ 位于坐标系 3 原点的*后方*：$d_4$ 等于负的前臂长度。
# * **J5、J6**：球面腕，三根轴交于一点（$a = d = 0$）。坐标系 6 位于工具点上，同样沿 $-X$ 方向：$d_6$ 等于负的腕部到工具的距离。
#
# DH 参数表并不说明机器人安装在哪里、握着什么工具。要补全它，还需要两个固定变换：$T_{\text{world},0}$（底座：坐标系 0 位于 J1 轴上、0.1 m 高的底座顶面，并经过旋转使 $x_0$ 指向机械臂的正前方 $-X$）和 $T_{6,\text{tool}}$（这里只是一个旋转，因为坐标系 6 已经位于该 site 上）：
#
# $$T_{\text{world,tool}}(q) = T_{\text{world},0}\; T_{0,1}(q_1) \cdots T_{5,6}(q_6)\; T_{6,\text{tool}} .$$

# %%
print("T_world_dh0 =\n", table.T_world_dh0.round(4) + 0.0)
print("T_dh6_tool =\n", table.T_dhn_site.round(4) + 0.0)

# %% [markdown]
# ## 练习 3.2：改动后机械臂的两行 DH 参数
#
# `arm6` 的一个变体有更长的前臂，滚转轴的位置也更高：它的 body `link4` 位于下面打印出的偏移处，其他一切不变。按 $[a\ (\text{m}), \alpha\ (°), d\ (\text{m}), \theta\ \text{offset}\ (°)]$ 的格式写出其 DH 参数表的第 3 行（J3 → J4）和第 4 行（J4 → J5）。单元格中预存的是一次典型的初次尝试，检查器会逐项指出错误：修改后重新运行该单元格。
#
# <details><summary>提示</summary>
#
# 结合新的偏移，重读上面 J3 → J4 和 J4 → J5 两条说明：J4 高出肘部轴线的高度，是两根互相垂直但不相交的轴之间的距离；前臂的长度沿 J4 自身的轴度量，而这根轴指向相反的方向。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# 0.05 m 的抬高量就是 $a_3$，$\alpha_3 = -90°$ 与之前相同；0.32 m 的前臂沿 $z_3 = +X$ 放置，但伸向 $-X$，所以 $d_4 = -0.32$ m；$d_3$、$a_4$ 和两个偏置都仍为 0。想看计算结果，就修改模型并推导参数表：
#
# ```python
# variant, _ = load("arm6")
# variant.body("link4").pos[:] = EXERCISE_3_2["pos"]
# print(dh_table_from_model(variant))
# my_rows = [[0.05, -90.0, 0.0, 0.0], [0.0, 90.0, -0.32, 0.0]]
# ```
#
# </details>

# %%
print("link4 in link3: arm6", model.body("link4").pos, "m; the variant", np.array(EXERCISE_3_2["pos"]), "m")
my_rows = [[0.05, -90.0, 0.0, 0.0],  # row 3: a3, alpha3, d3, theta3 offset
           [0.0, 90.0, 0.32, 0.0]]   # row 4: a4, alpha4, d4, theta4 offset
print(check_exercise_3_2(my_rows))

# %% [markdown]
# ## 改进型（Craig）DH 约定
#
# Craig 的教材和许多产品手册采用*改进型* DH 约定：坐标系 $i$ 位于关节 $i$ 自身的轴上，并且每一行先乘 $x$ 部分：
#
# $$T^{\text{mod}}_{i-1,i} = \mathrm{Rot}_x(\alpha_{i-1})\; \mathrm{Trans}_x(a_{i-1})\; \mathrm{Rot}_z(\theta_i)\; \mathrm{Trans}_z(d_i).$$
#
# 在标准乘积中，把每一行的 $z$ 部分与 $x$ 部分从中间切开再重新组合：改进型的第 $i$ 行取标准第 $i$ 行的 $d_i, \theta_i$ 和第 $i-1$ 行的 $a_{i-1}, \alpha_{i-1}$（$a_0 = \alpha_0 = 0$）；最后一行的 $x$ 部分并入工具变换。对我们的机械臂，用 `armbook.dh.modified_dh_table` 得到：

# %%
mod_table = modified_dh_table(table)
print("standard:\n" + str(table))
print("modified (Craig):\n" + str(mod_table))
Q_check = chain.sample_q(200, np.random.default_rng(5))
gap_mod = max(np.abs(fk_modified_dh_world(mod_table, q) - fk_mujoco(model, data, chain, q)).max() for q in Q_check)
print(f"modified DH vs MuJoCo over {len(Q_check)} q: largest difference {gap_mod:.0e}")
misread = ModifiedDHTable(tuple(ModifiedDHRow(r.a, r.alpha, r.d, r.theta_offset, r.joint) for r in table.rows),
                          table.T_world_dh0, table.T_dhn_site, table.joints)
gap_misread = np.linalg.norm(fk_modified_dh_world(misread, np.zeros(6))[:3, 3] - chain.fk(np.zeros(6))[:3, 3])
print(f"the standard rows read as modified ones: the tool at q = 0 is {gap_misread:.3f} m off")

# %% [markdown]
# $\alpha$ 和 $a$ 两列下移了一行（$a_6 = \alpha_6 = 0$，所以工具变换不变），两种约定给出相同的工具位姿。如果按错误的约定解读，同样的数值描述的就是另一台机械臂（最后一行输出）：务必弄清产品手册用的是哪一种。
#
# ## 动手实现：把 FK 写成变换的乘积
#
# `arm6` 的全部 FK 只需十来行：从底座开始，每个关节乘一个标准 DH 变换，最后乘上工具变换。`compare_fk` 在 $q = 0$ 以及关节限位内的 199 个随机构型上把它与 MuJoCo 对比。故意改错再运行该单元格（交换 `T_i` 中的两个因子，或去掉 `table.T_world_dh0`）：检查结果会显示你的函数在哪里出现偏差，下面的演示也会报告由你的函数算出的工具位置。

# %%
def Rot_z(angle):
    return make_transform(rot_z(angle), np.zeros(3))


def Rot_x(angle):
    return make_transform(rot_x(angle), np.zeros(3))


def Trans(x, y, z):
    return make_transform(np.eye(3), [x, y, z])


def my_fk(q):
    """T_world_tool(q) = T_world_dh0 · Π_i Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i) · T_dh6_tool (m, rad)."""
    T_world_tool = table.T_world_dh0
    for row, q_i in zip(table.rows, q):
        theta_i = q_i + row.theta_offset
        T_i = Rot_z(theta_i) @ Trans(0, 0, row.d) @ Trans(row.a, 0, 0) @ Rot_x(row.alpha)
        T_world_tool = T_world_tool @ T_i
    return T_world_tool @ table.T_dhn_site


print(compare_fk(my_fk))

# %% [markdown]
# ## 实时演示：随机械臂运动的 DH 坐标系
#
# 半透明的机械臂上画出了它的 DH 坐标系：红色箭头是 $x_i$ 轴，蓝色箭头是 $z_i$ 轴（下一个关节的轴）。关节 $i$ 带动坐标系 $i$ 到 6，而坐标系 0 到 $i-1$ 保持不动。读数把由你的 `my_fk` 算出的工具位置与 MuJoCo 的结果进行比较。

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.fk import arm6_dh_frames

frames_demo = arm6_dh_frames(fk=my_fk)
frames_demo.offline("j2", np.linspace(-50, 50, 21), title="Shoulder j2: frames 2 to 6 move, 0 and 1 stay")
frames_demo.offline("j4", np.linspace(-180, 180, 25), title="Forearm roll j4: only the wrist frames turn")
frames_demo

# %% [markdown]
# ## 练习 3.3：DH 基坐标系中的工具
#
# 一个标定程序在 DH 坐标系 0 而不是世界坐标系中工作：它需要下列关节值处的工具位姿 $T_{\text{dh0,tool}}$。请用 `chain.fk(q)`（$T_{\text{world,tool}}$）和 `table.T_world_dh0` 构造它。单元格中预存的是一次典型的初次尝试；修改后重新运行该单元格。
#
# <details><summary>提示</summary>
#
# 把坐标系名称串起来：$T_{\text{dh0,tool}} = T_{\text{dh0},?}\; T_{?,\text{tool}}$，内侧的两个名称必须相同。你手上的两个矩阵中，哪一个是 $T_{\text{dh0,world}}$？`invert_transform` 给出刚体变换的逆。
#
# </details>
#
# <details><summary>参考答案</summary>
#
# $T_{\text{dh0,tool}} = T_{\text{dh0,world}}\; T_{\text{world,tool}} = T_{\text{world,dh0}}^{-1}\; T_{\text{world,tool}}$。不含底座的 DH 乘积给出同一个矩阵：`fk_dh(table, q_ex) @ table.T_dhn_site`。
#
# ```python
# my_T_dh0_tool = invert_transform(table.T_world_dh0) @ chain.fk(q_ex)
# ```
#
# </details>

# %%
q_ex = np.radians(EXERCISE_3_3["q_deg"])
print("q =", EXERCISE_3_3["q_deg"], "deg")
my_T_dh0_tool = table.T_world_dh0 @ chain.fk(q_ex)
print(check_exercise_3_3(my_T_dh0_tool))

# %% [markdown]
# ## 陷阱：修改 qpos 之后的过期结果
#
# MuJoCo 把关节值（`data.qpos`）和由它们计算出的一切（`xpos`、`site_xpos`、`site_xmat`，以及构成雅可比矩阵的那些量）都放在同一个 `MjData` 中，而只有在你运行某个计算阶段时才重新计算后者。写入 `qpos` 不会改变任何其他东西：你读到的是上一个构型的结果，既没有报错，也没有警告。原章节称忘记调用 `mj_forward` 是初学者最常见的 bug 之一。下面的单元格直接调用 `mujoco`，这样犯的错误就和你在自己的代码里会犯的一样。
#
# **过期的位置。** `load` 在 $q = 0$ 处运行过 `mj_forward`；设置新的关节值，分别在重新计算之前和之后读取工具位置：

# %%
model, data = load("arm6")
ee = site_id(model, "end_effector")
q_new = np.array([0.5, -0.4, 0.9, 0.3, -0.6, 0.2])
p_at_load = data.site_xpos[ee].copy()
data.qpos[:6] = q_new
p_read_now = data.site_xpos[ee].copy()  # qpos changed, nothing recomputed
mujoco.mj_forward(model, data)
p_true = data.site_xpos[ee].copy()
print("tool at load time (q = 0):         ", p_at_load.round(4))
print("read right after setting qpos:     ", p_read_now.round(4))
print("after mj_forward (the real answer):", p_true.round(4))

# %% [markdown]
# 第二行又是第一行：旧的答案。
#
# **过期的雅可比矩阵。** `mj_jacSite` 同样不读取 `qpos`，只读取之前各计算阶段存入 `data` 的内容。`site_jacobian(..., recompute=False)` 就是单纯的 `mj_jacSite`（取机械臂的六列）：

# %%
model, data = load("arm6")  # forwarded at q = 0
J_pos_at_load, _ = site_jacobian(model, data, "end_effector", recompute=False)
data.qpos[:6] = q_new
J_pos_stale, _ = site_jacobian(model, data, "end_effector", recompute=False)
mujoco.mj_forward(model, data)
J_pos_fresh, _ = site_jacobian(model, data, "end_effector", recompute=False)
print(f"stale vs fresh Jacobian: largest difference {np.abs(J_pos_stale - J_pos_fresh).max():.4f} m/rad")
print(f"stale vs the one at q = 0: largest difference {np.abs(J_pos_stale - J_pos_at_load).max():.1e} m/rad")

# %% [markdown]
# 过期的雅可比矩阵恰好是旧构型的雅可比矩阵，而不是全零。用它驱动的 IK 循环会朝错误的方向迭代，收敛很慢，甚至根本不收敛。
#
# **规则。** 每次修改 `qpos` 之后，在读取位置、姿态或雅可比矩阵之前，先调用 `mujoco.mj_forward(model, data)`；在对性能要求高的循环中，先 `mj_kinematics` 再 `mj_comPos` 就够了（见最后一个深入探讨中的测量）。本书的辅助函数（`ArmState.update`、`fk_mujoco`，以及默认 `recompute=True` 的 `site_jacobian`）会替你完成这一步。
#
# ## 自我检测
#
# 1. 为什么正运动学总是恰好有一个解，而逆运动学可能无解或有多个解？
# 2. 在二连杆公式中，为什么连杆 2 用的角度是 $q_1 + q_2$ 而不是 $q_2$？
# 3. 在 $T = R_y(q_1)\,\mathrm{Trans}_z(L_1)\cdots$ 中，如果交换前两个因子，会出什么问题？
# 4. 某一行 DH 参数中 $a_i = 0$、$\alpha_i = 90°$。这说明关节 $i$ 和 $i+1$ 之间是什么关系？
# 5. 为什么在我们这台机械臂的参数表中，$d_4$ 和 $d_6$ 是负的？
# 6. 一篇论文给出了 DH 参数表，却没有说明用的是哪种约定。为什么这很要紧？
# 7. 你在一个之前计算过的 `MjData` 上修改了 `data.qpos`，然后调用 `mj_jacSite`。得到的是全零吗？代价最小的正确修复是什么？
#
# <details><summary>答案</summary>
#
# 1. FK 是矩阵的乘积，每个矩阵完全由一个关节值决定；乘积总是存在且唯一。IK 问的是哪些输入能给出想要的输出，而一个映射可能到达不了目标（在工作空间之外），也可能从多个输入到达同一目标（肘部向上/向下、腕部翻转）。
# 2. 连杆 2 安装在连杆 1 上：肩关节转动时，前臂随之转动。它在世界坐标系中的方向是肩关节角加上肘关节角。
# 3. $\mathrm{Trans}_z(L_1)\,R_y(q_1)$ 先竖直向上移动 $L_1$，然后才转动：无论 $q_1$ 取何值，肘部总是落在 $(0, L_1)$。平移必须跟在旋转之后，才能沿着转过之后的连杆方向进行。
# 4. 它们的轴以直角（$\alpha_i = 90°$）相交（$a_i = 0$：沿公垂线没有距离），就像我们的 J1 和 J2，或腕部的几根轴。
# 5. J4 和 J6 绕各自连杆的 $+X$ 转动，而前臂和工具都伸向 $-X$，所以下一个坐标系位于前一个坐标系的负 $z$ 方向上。DH 允许负的偏移；若改为翻转某根轴，则会使关节角的符号反过来。
# 6. 在标准约定中，$a_i, \alpha_i$ 与 $d_i, \theta_i$ 位于同一行；在改进型约定中它们下移一行，而且各因子的相乘顺序也不同。同样的数值按另一种约定解读，描述的是另一台机械臂。
# 7. 不是：你得到的是上一个构型的过期雅可比矩阵。只有全新的 `MjData` 才会给出全零。先运行 `mj_kinematics` 再运行 `mj_comPos`（或者干脆调用 `mj_forward`）。
#
# </details>
#
# ## 小结
#
# * FK 把关节值映射到唯一一个工具位姿，总是存在且唯一；IK 是这个映射的逆，可能找到零个、一个或多个解。
# * 用三角函数、变换和 MuJoCo 三种方法算出的二连杆末端位置一致；连杆 2 指向 $q_1 + q_2$。
# * DH 参数表为每根连杆给出 $(a, \alpha, d, \theta)$；我们这台机械臂由模型推导出的真实参数表，还需要两个固定变换（世界 → 坐标系 0，坐标系 6 → 工具）。改进型（Craig）约定中 $a, \alpha$ 下移一行，各因子的顺序也相反。
# * 六轴机械臂的 FK 只需十来行矩阵乘法，而你写的版本与 MuJoCo 一致。
# * MuJoCo 从不自动重新计算：修改 `qpos` 之后，位置和雅可比矩阵都保持过期，直到调用 `mj_forward`（对雅可比矩阵来说，最低要求是 `mj_kinematics` + `mj_comPos`）。

# %% [markdown]
# ## 深入探讨：三种 FK，2000 个构型
#
# *支撑“库中各种 FK 结果一致”这一说法的测量；本书其余部分不依赖本节。*
#
# 在关节限位内取 2000 个固定随机种子生成的关节向量，分别用以下三种方法计算每个向量对应的位姿：(1) 从模型读出的变换链，(2) DH 参数表加上它的两个固定变换，(3) MuJoCo。位置以米为单位比较，旋转则比较两个旋转矩阵之差的最大元素。

# %%
model, data = load("arm6")
Q = chain.sample_q(2000, np.random.default_rng(3))
worst = {"chain": [0.0, 0.0], "DH": [0.0, 0.0]}
for q6 in Q:
    T_mujoco = fk_mujoco(model, data, chain, q6)
    for name, T in (("chain", chain.fk(q6)), ("DH", fk_dh_world(table, q6))):
        worst[name][0] = max(worst[name][0], np.abs(T[:3, 3] - T_mujoco[:3, 3]).max())
        worst[name][1] = max(worst[name][1], np.abs(T[:3, :3] - T_mujoco[:3, :3]).max())
for name, (dp, dR) in worst.items():
    print(f"{name:>5} vs MuJoCo over {len(Q)} q: worst position {dp:.0e} m, worst rotation entry {dR:.0e}")
print("all within 1e-12:", max(max(v) for v in worst.values()) < 1e-12)

# %% [markdown]
# 两者的差异都在舍入误差的量级。运行时三者不共用任何代码：一个是遍历模型的 body，一个是 24 个数的参数表（由 $q = 0$ 时的轴一次性推导得出），还有一个是 MuJoCo 的 C 实现。在另外 2000 个构型上的一致，才是对推导出的参数表的真正检验。

# %% [markdown]
# ## 深入探讨：雅可比矩阵何时全为零，它需要哪些计算阶段？
#
# *写给在 MuJoCo 上编写自己的高性能循环的读者；本书其余部分不依赖本节。*
#
# 原章节的故障排查表写道：“`mj_jacSite` 返回全零 → 你忘了调用 `mj_forward`”。在一个从未经过任何计算的 `MjData` 上检验一下：

# %%
fresh = mujoco.MjData(model)
fresh.qpos[:6] = q_new
for field in ("site_xpos", "xpos", "xanchor", "xaxis", "cdof", "subtree_com"):
    print(f"fresh MjData: largest |{field}| = {np.abs(getattr(fresh, field)).max()}")
J_pos, J_rot = site_jacobian(model, fresh, "end_effector", recompute=False)
print("mj_jacSite on it: all zeros?", not J_pos.any() and not J_rot.any())

# %% [markdown]
# 所以这个说法只在一种情况下成立：一个全新的、位置相关计算阶段从未运行过的 `MjData`。而对于之前计算过一次的 `MjData`（由 `armbook.models.load` 得到的每个 `MjData` 都是如此），忘记更新会得到一个**过期的**、非零的雅可比矩阵（即上面所说的陷阱），这更难察觉。
#
# **最低要求是什么？** `mj_jacSite` 读取三样东西：site 位置 `site_xpos`（来自 `mj_kinematics`），以及 `cdof`（每个关节的运动轴，表示为 6 维向量）和 `subtree_com`（这些量所参照的参考点），后两者都来自 `mj_comPos`。MuJoCo 编程指南只说，必须已针对当前状态运行过与位置相关的计算阶段，稳妥起见应先调用 `mj_forward`。在全新的 `MjData` 上逐一测量每种做法，并与 `mj_forward` 对比；另外再测一种混合情形：一个在 $q = 0$ 处计算过的 `MjData`，随后修改了 `qpos`，并且只重新运行了 `mj_kinematics`（视图更新时就是这样做的）：

# %%
print("MuJoCo", mujoco.__version__)
mujoco.mj_forward(model, fresh)
J_ref = np.hstack(site_jacobian(model, fresh, "end_effector", recompute=False))
recipes = {
    "nothing": [],
    "mj_kinematics only": [mujoco.mj_kinematics],
    "mj_comPos only": [mujoco.mj_comPos],
    "mj_kinematics + mj_comPos": [mujoco.mj_kinematics, mujoco.mj_comPos],
    "mj_forward": [mujoco.mj_forward],
}
for name, stages in recipes.items():
    d = mujoco.MjData(model)
    d.qpos[:6] = q_new
    for stage in stages:
        stage(model, d)
    J = np.hstack(site_jacobian(model, d, "end_effector", recompute=False))
    print(f"fresh, {name:<26}: all zeros {str(not J.any()):<5}  error vs mj_forward {np.abs(J - J_ref).max():.1e}")
model, used = load("arm6")  # computed at q = 0
J_old = np.hstack(site_jacobian(model, used, "end_effector", recompute=False))
used.qpos[:6] = q_new
mujoco.mj_kinematics(model, used)
J = np.hstack(site_jacobian(model, used, "end_effector", recompute=False))
print(f"used at q = 0, then mj_kinematics only: all zeros {str(not J.any()):<5}  error vs mj_forward "
      f"{np.abs(J - J_ref).max():.1e}, vs the q = 0 Jacobian {np.abs(J - J_old).max():.1e}")

# %% [markdown]
# MuJoCo 的实际行为，经测量如下（版本号见上方输出）：
#
# * 只调用 `mj_kinematics` **不够**。在全新的 `MjData` 上，它让 `cdof` 保持为零，所以雅可比矩阵仍然全为零；在用过的 `MjData` 上，它把新的位置和旧的轴混在一起，得到的雅可比矩阵既不是旧的，也不是新的。
# * 只调用 `mj_comPos` 也不够：它根据 `mj_kinematics` 算出的关节轴和锚点来构造 `cdof`，而这些量仍然为零。
# * 先 `mj_kinematics` 再 `mj_comPos`，得到的雅可比矩阵与 `mj_forward` 完全相同：这一对调用就是最低要求。`mj_forward` 做的事情多得多（速度、力、接触），所以它是稳妥的默认选择，而这一对调用则是高性能 IK 循环中的快速路径。
