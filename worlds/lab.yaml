# builtin:lab, resembling the lab experiment of Strand & Dillmann (Sec. V-C): three rooms and one
# corridor (a "floor") of 20 m, longer than the scanner's 8 m range, about 170 m2 in all.
# This file is compiled into the library; `gridnbv world --world worlds/lab.yaml` loads it too.
gridnbv_world: 1
name: lab
ceiling_height_m: 2.6
defaults: {wall_height_m: 2.6, wall_thickness_m: 0.15, door_height_m: 2.0, door_width_m: 0.9}
walls:
  - points: [[0, 0], [20, 0], [20, 8.5], [0, 8.5]]
    closed: true
  - points: [[0, 2], [20, 2]]          # corridor wall, one door per room
  - points: [[7, 2], [7, 8.5]]
  - points: [[13, 2], [13, 8.5]]
doors:
  - center: [3.5, 2]
  - center: [10, 2]
  - center: [16.5, 2]
boxes:
  - name: obstacle in the middle of room A
    min: [2.9, 4.65, 0]
    max: [4.1, 5.85, 1.0]
  - name: table top
    min: [9.2, 5.6, 0.72]
    max: [10.8, 6.4, 0.76]
  - {name: table leg, min: [9.25, 5.65, 0], max: [9.3, 5.7, 0.72]}
  - {name: table leg, min: [10.7, 5.65, 0], max: [10.75, 5.7, 0.72]}
  - {name: table leg, min: [9.25, 6.3, 0], max: [9.3, 6.35, 0.72]}
  - {name: table leg, min: [10.7, 6.3, 0], max: [10.75, 6.35, 0.72]}
  - name: shelf above robot height
    min: [19.525, 4.0, 1.5]
    max: [19.925, 6.0, 1.9]
floor_regions:
  - name: downward step at the corridor's end
    polygon: [[18, 0], [20, 0], [20, 2], [18, 2]]
    z_m: -0.15
rooms:
  - {name: corridor, type: floor, polygon: [[0, 0], [20, 0], [20, 2], [0, 2]]}
  - {name: room A, polygon: [[0, 2], [7, 2], [7, 8.5], [0, 8.5]]}
  - {name: room B, polygon: [[7, 2], [13, 2], [13, 8.5], [7, 8.5]]}
  - {name: room C, polygon: [[13, 2], [20, 2], [20, 8.5], [13, 8.5]]}
start: {x: 1.5, y: 4.0, yaw_deg: 0}
