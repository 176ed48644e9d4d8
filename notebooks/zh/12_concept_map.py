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
# [English](../12_concept_map.ipynb) · **中文**

# %% [markdown]
# # 12 · 概念图与术语表
#
# **学习目标。** 学完本章，你能够
#
# 1. 用一句话分别说出机械臂运动学的十一个核心概念；
# 2. 说出每个概念在书中何处讲授、由哪个 `armbook` 函数实现；
# 3. 理清这些概念如何由连杆和关节一路递进到冗余；
# 4. 查到书中任何术语的中英文名称，便于对照阅读原始资料。
#
# 本章是一张地图，而不是一节课：每一行都指回讲授该概念的那一章。这些表格不是手工录入本页的，而是由 `armbook.glossary` 中的数据生成；末尾的检查会确认每个链接都指向确实使用了该术语的章节，每个列出的函数也确实存在。

# %%
from armbook.language import set_language

set_language("zh")

# %%
from IPython.display import Markdown

# Built on armbook.glossary (this chapter's concept module)
from armbook.glossary import CONCEPTS, GLOSSARY, check_entries, markdown_table

# %% [markdown]
# ## 概念图
#
# 原始章节表格中的十一个概念，以及它们各自在 MuJoCo 中对应的东西。章号链接到讲授该概念的章节。

# %%
Markdown(markdown_table(CONCEPTS))

# %% [markdown]
# ## 一次运行走遍整张图
#
# 同样的十一个概念写成代码，在本书的 6 轴机械臂上运行，每个概念输出一行（位姿与 TCP 共用一行）：

# %%
import numpy as np

from armbook.fk import KinematicChain
from armbook.frames import site_pose
from armbook.ik import IKSolver, solve_ik
from armbook.jacobian import site_jacobian
from armbook.joints import set_q
from armbook.models import load
from armbook.redundancy import degree_of_redundancy
from armbook.singularity import singular_values
from armbook.workspace import reach_bound

model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
joints = IKSolver(model, "end_effector").joints
print("link:        bodies from the world to the TCP:", [link.body for link in chain.links])
print("joint:       " + ", ".join(f"{j.name} ({j.kind})" for j in joints))
print(f"DOF:         model.nv = {model.nv} in the whole model, {len(joints)} of them move the TCP")
q = np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0])
T_world_tcp = chain.fk(q)
print("FK:          q =", np.degrees(q).round(1), "deg -> TCP at", T_world_tcp[:3, 3].round(4), "m")
set_q(model, data, joints, q)
J_pos, J_rot = site_jacobian(model, data, "end_effector", joints)  # recomputes the kinematics first
print("pose / TCP:  MuJoCo's end_effector site pose equals the FK transform:",
      np.allclose(site_pose(model, data, "end_effector").T, T_world_tcp, atol=1e-12))
bound = reach_bound(model, "end_effector")
print("workspace:  ", bound.quick_test(bound.p_world + [0.9, 0, 0]))
J = np.vstack([J_pos, J_rot])
print("Jacobian:    6 x 6, singular values", singular_values(J).round(3))
set_q(model, data, joints, np.zeros(6))
J_zero = np.vstack(site_jacobian(model, data, "end_effector", joints))
print("singularity: at q = 0 (J5 = 0, wrist singular) the smallest singular value is below 1e-12:",
      bool(singular_values(J_zero)[-1] < 1e-12))
print("IK:         ", solve_ik(model, None, T_world_tcp, q0=np.zeros(6), mode="pose"))
print(f"redundancy:  joint directions to spare for a position task: {degree_of_redundancy(J_pos)}, "
      f"for the full pose: {degree_of_redundancy(J)}")

# %% [markdown]
# ## 概念之间的联系
#
# 自上而下阅读这张图，每个概念都建立在前面的概念之上：
#
# * **连杆**由**关节**连接而成机械臂；每个旋转或移动关节增加一个**自由度**（第 1 章）。
# * **位姿**是位置加上姿态；我们关心的是**工具中心点 TCP** 的位姿，即工具上的那个点（第 2 章）。
# * **正运动学**把关节值变为 TCP 位姿，每次都只有一个答案（第 3 章）。让它遍历所有允许的关节值，扫出的就是**工作空间**（第 4、5 章）。
# * 正运动学的导数是**雅可比矩阵**（第 6 章）。它丢失某个方向的地方，机械臂就处于**奇异位形**（第 7 章）。
# * **逆运动学**把正运动学倒过来求解：机械臂的构型允许时用解析解，否则用雅可比步迭代，并在奇异位形附近加阻尼（第 8 章），再借助第 10 章的故障图集排查问题。第 11 章让它们在同一个任务中协同工作：在 MuJoCo 物理仿真中完成一次抓取与放置。
# * 当机械臂的关节多于任务所需时，IK 会有一整族解：这就是**冗余**，多余的关节运动构成雅可比矩阵的零空间（第 9 章）。
#
# ## 术语表
#
# 书中的其他术语，按各章引入的先后排列：

# %%
Markdown(markdown_table(GLOSSARY))

# %% [markdown]
# ## 逐一核对每个链接和函数
#
# `check_entries` 逐条检查两张表：章节文件存在并且用到了该术语（或其常见写法之一），列出的 `armbook` 对象可以导入。函数或章节一旦改名，就会在这里作为问题报告出来，而不会变成一个死链接。

# %%
print(check_entries(CONCEPTS + GLOSSARY))

# %% [markdown]
# ## 延伸阅读
#
# 原始章节最后给出了四个延伸阅读方向。下面列出它们，并说明读完本书之后各自适合用来做什么：
#
# * **B. Siciliano, L. Sciavicco, L. Villani, G. Oriolo, *Robotics: Modelling, Planning and Control*（Springer，2009）。** 经典的工程教科书。其第 2 章讲运动学（DH 坐标系，即本书第 3 章采用的标准约定），第 3 章讲微分运动学与静力学，其中 3.3 节讲运动学奇异位形，还有本书第 7、8 章所用的逆运动学算法。可以读它来了解本书第 3 至 8 章背后的推导，以及许多类机械臂的解析解。
# * **K. M. Lynch, F. C. Park, *Modern Robotics: Mechanics, Planning, and Control*（Cambridge University Press，2017；作者网站上有免费预印本和视频）。** 用旋量理论和指数映射讲述同样的内容，这也是 `armbook.so3` 背后的视角。其第 5 章“速度运动学与静力学”与本书第 6、7 章相互呼应：空间雅可比与物体雅可比、可操作度椭球与力椭球、奇异位形。
# * **关于阻尼最小二乘法的一份讲义。** 原始章节提到了一份关于 DLS 的简短讲义。这一方法本身可追溯到 C. W. Wampler（1986）以及 Y. Nakamura 和 H. Hanafusa（1986）；S. R. Buss 的 *Introduction to Inverse Kinematics with Jacobian Transpose, Pseudoinverse and Damped Least Squares methods*（2004，讲用雅可比转置、伪逆和阻尼最小二乘法求解逆运动学）是一篇易读的综述，比较了本书第 7 章的几种步长，并讨论了如何选择 λ。
# * **MuJoCo 文档**（mujoco.readthedocs.io）：*Modeling* 一章讲 MJCF（body、joint、site、keyframe：对应第 1 章），*Computation* 和 *API* 两章讲 `mj_kinematics`、`mj_jacSite` 等函数计算的是什么（对应第 3、6 章）。
#
# 本书还借重另外两类资料：J. J. Craig, *Introduction to Robotics: Mechanics and Control*（Pearson，第 4 版，2017），第 3 章的改进 DH 约定即出自此书；以及 `benchmarks/compare.py` 用来与 armbook 对比的几个 IK 库（dm_control 的 `inverse_kinematics`、mink、ikpy），它们的源代码都很短，读完第 8 章就能看懂。
#
# 网址会变动；请按书名或标题搜索。

# %% [markdown]
# ## 自我检测
#
# 1. arm6 模型的机械臂有六个关节，而 `model.nv` 却更大。还有什么被计入了？
# 2. 图中哪两个概念互为逆过程？其中哪一个总是恰好有一个答案？
# 3. 雅可比矩阵如何把正运动学和奇异位形联系起来？
# 4. 只要求 6 轴机械臂到达一个位置时，还剩下多少个关节方向？这叫什么？
# 5. 要查找阻尼最小二乘的原始资料，你会用哪个中文术语搜索？
#
# <details><summary>答案</summary>
#
# 1. 整个模型的每一个自由度：夹爪两根手指的移动关节，以及自由浮动方块的六个自由度。
# 2. 正运动学与逆运动学。正运动学总是恰好有一个答案；逆运动学可能无解、有多个解或无穷多个解。
# 3. 它是正运动学的导数，$J = \partial x / \partial q$；奇异位形就是 $J$ 降秩的构型，此时工具的某个运动方向无法产生。
# 4. 三个（六个关节，三个位置分量）：这就是冗余；这些关节运动构成位置雅可比矩阵的零空间。
# 5. 阻尼最小二乘。
#
# </details>
#
# ## 小结
#
# * 十一个概念撑起了全书：连杆、关节、自由度、位姿、TCP、工作空间、FK、IK、雅可比矩阵、奇异位形和冗余；每个概念在这里都有一行说明、一个章节和一个函数。
# * 它们层层相依：关节提供自由度，FK 把它们映射为位姿，FK 的导数是雅可比矩阵，雅可比矩阵降秩即奇异位形，IK 则借助雅可比矩阵求 FK 的逆。
# * 术语表收录了书中的其他术语及其中文名称。
# * 两张表都是 `armbook.glossary` 中的数据，在这里生成，每次运行都会检查，因此其中的链接和函数名不会在无人察觉的情况下失效。
