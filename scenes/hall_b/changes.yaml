# The eight Hall B changes of the DeltaSeek ablation, two per observability class.
# Figures from the paper authors' public reference scenario
# hall_b_ablation_deviations.yaml (../shared/reference/deltaseek/ros2_ws/src/
# deltaseek_gazebo/config/benchmarks/), rewritten here in the same schema.
schema_version: 1
scenario:
  id: hall_b_ablation
  seed: 0
  description: >-
    Eight hand-placed changes in Hall B, two in each observability class:
    trivial (large objects in open floor), height (on top of the 2.25 m fit-out
    units, above the chassis camera's reach), incidence (a face nearly parallel
    to the usual sightline) and occluded (in another object's shadow).
deviations:
  - id: T1-pallet-stack
    type: unexpected
    class: trivial
    severity: 0.8
    element:
      id: T1-pallet-stack
      ifc_class: IfcBuildingElementProxy
      name: 'Pallet stack in open floor (unmodelled)'
      pose: {xyz: [5.2, -1.8, 0.8], rpy: [0, 0, 0.3]}
      geometry: {type: box, size: [1.2, 0.9, 1.6]}
      material: {rgba: [0.62, 0.36, 0.14, 1]}
      static: true
      collision: true
  - id: T2-site-cabin
    type: unexpected
    class: trivial
    severity: 0.7
    element:
      id: T2-site-cabin
      ifc_class: IfcBuildingElementProxy
      name: 'Site storage box in open floor (unmodelled)'
      pose: {xyz: [8.3, -3.6, 0.7], rpy: [0, 0, -0.2]}
      geometry: {type: box, size: [1, 0.8, 1.4]}
      material: {rgba: [0.55, 0.18, 0.16, 1]}
      static: true
      collision: true
  - id: H1-rack-tote
    type: unexpected
    class: height
    severity: 0.5
    element:
      id: H1-rack-tote
      ifc_class: IfcBuildingElementProxy
      name: 'Tote on top of storage rack A (unmodelled)'
      pose: {xyz: [9.4, 1, 2.33], rpy: [0, 0, 0.35]}
      geometry: {type: box, size: [0.5, 0.45, 0.16]}
      material: {rgba: [0.78, 0.66, 0.42, 1]}
      static: true
      collision: true
  - id: H2-cabinet-carton
    type: unexpected
    class: height
    severity: 0.5
    element:
      id: H2-cabinet-carton
      ifc_class: IfcBuildingElementProxy
      name: 'Carton on top of cabinet B (unmodelled)'
      pose: {xyz: [4.2, 5.6, 2.335], rpy: [0, 0, -0.42]}
      geometry: {type: box, size: [0.45, 0.4, 0.17]}
      material: {rgba: [0.78, 0.66, 0.42, 1]}
      static: true
      collision: true
  - id: I1-window-displaced
    type: displaced
    class: incidence
    severity: 0.7
    target: 1s7WttW8LF3wo3GFHzG4IH
    translation: [0.35, 0, -0.18]
  - id: I2-standing-panel
    type: unexpected
    class: incidence
    severity: 0.6
    element:
      id: I2-standing-panel
      ifc_class: IfcBuildingElementProxy
      name: 'Sheet standing on edge, perpendicular to the south wall (unmodelled)'
      pose: {xyz: [7.8, -5.28, 0.65], rpy: [0, 0, 1.5551]}
      geometry: {type: box, size: [1.1, 0.05, 1.3]}
      material: {rgba: [0.72, 0.7, 0.55, 1]}
      static: true
      collision: true
  - id: O1-crate-behind-stack
    type: unexpected
    class: occluded
    severity: 0.6
    element:
      id: O1-crate-behind-stack
      ifc_class: IfcBuildingElementProxy
      name: 'Low crate south of the pallet stack (unmodelled)'
      pose: {xyz: [5.2, -2.85, 0.225], rpy: [0, 0, -0.31]}
      geometry: {type: box, size: [0.5, 0.5, 0.45]}
      material: {rgba: [0.45, 0.47, 0.5, 1]}
      static: true
      collision: true
  - id: O2-drum-behind-rack
    type: unexpected
    class: occluded
    severity: 0.6
    element:
      id: O2-drum-behind-rack
      ifc_class: IfcBuildingElementProxy
      name: 'Drum north of storage rack A (unmodelled)'
      pose: {xyz: [9.4, 2.75, 0.475], rpy: [0, 0, 0]}
      geometry: {type: box, size: [0.55, 0.55, 0.95]}
      material: {rgba: [0.2, 0.42, 0.3, 1]}
      static: true
      collision: true
