# Fit-out units of Hall B: the two modelled elements of the reference scene
# ../shared/reference/deltaseek/ros2_ws/src/deltaseek_gazebo/config/benchmarks/
# hall_b_ablation_nominal.yaml (its last two elements, copied as they are there).
# The IFC export holds no furniture; the reference's fitout_note says why they
# exist: occlusion and height-limited observability need something to stand
# behind or on top of, and their 2.25 m height sits between the chassis camera's
# reach and the 2.44 m ceiling.
#
#   deltaseek import --ifc ERS_B_STRUCT.ifc --out hall_b --room 2.7 -6.55 10.1 6.5 \
#     --z -0.2 2.55 --room-id hall_b --overlay scenes/overlays/hall_b_fitout.yaml
elements:
- id: fitout-rack-a
  ifc_class: IfcFurnishingElement
  name: Storage rack A (modelled)
  pose:
    xyz: [9.4, 1.0, 1.125]
    rpy: [0.0, 0.0, -0.0157]
  geometry:
    type: box
    size: [0.6, 2.4, 2.25]
  material:
    rgba: [0.42, 0.45, 0.48, 1.0]
  static: true
  collision: true
- id: fitout-cabinet-b
  ifc_class: IfcFurnishingElement
  name: Tall cabinet B (modelled)
  pose:
    xyz: [4.2, 5.6, 1.125]
    rpy: [0.0, 0.0, -0.0157]
  geometry:
    type: box
    size: [1.8, 0.6, 2.25]
  material:
    rgba: [0.42, 0.45, 0.48, 1.0]
  static: true
  collision: true
