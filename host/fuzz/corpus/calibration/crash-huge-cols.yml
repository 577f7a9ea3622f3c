%YAML:1.0
---
image_width: 160
image_height: 120
camera_matrix: !!opencv-matrix
   rows: 3
   cols: oÙs: 4
   dt: d
   data: [ -0.2, 0.05, 0.001, -0.001 ]
