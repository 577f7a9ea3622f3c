%YAML:1.0
---
i       -1.699784826ddmera_matrixeight: ‘20
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   : !!opencv-matrix
   rows: 3
   150., 60., 0., distortion_coeffic1 ]
effic1 ]
