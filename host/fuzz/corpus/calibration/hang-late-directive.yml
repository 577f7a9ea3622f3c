%YAML:1.istortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 4
   dt: d
   data: [ -1.2, 0.05, 0.001,(-0.001N2cv9ExceptionE ]
%YA-
