# Benchmark: 2500 objects (spheres, boxes, cylinders, cones) on a 50 x 50 field.
Globals: picwidth 320 picheight 240 :end
Plane: offset 0 texture: color 0.6 0.6 0.6 :end :end
Sphere: centre -19.60 -7.60 0.30 radius 0.3 texture: color 0.30 1.00 0.40 :end :end
Cylinder: start -19.60 -6.80 0 end -19.60 -6.80 0.70 radius 0.2 texture: color 0.38 0.92 0.55 :end :end
Sphere: centre -19.60 -6.00 0.48 radius 0.3 texture: color 0.45 0.85 0.70 :end :end
Cylinder: start -19.60 -5.20 0 end -19.60 -5.20 1.30 radius 0.2 texture: color 0.53 0.77 0.85 :end :end
Sphere: centre -19.60 -4.40 0.36 radius 0.3 texture: color 0.61 0.69 0.50 :end :end
Cylinder: start -19.60 -3.60 0 end -19.60 -3.60 0.90 radius 0.2 texture: color 0.69 0.61 0.65 :end :end
Sphere: centre -19.60 -2.80 0.54 radius 0.3 texture: color 0.76 0.54 0.80 :end :end
Cylinder: start -19.60 -2.00 0 end -19.60 -2.00 0.50 radius 0.2 texture: color 0.84 0.46 0.45 :end :end
Sphere: centre -19.60 -1.20 0.42 radius 0.3 texture: color 0.92 0.38 0.60 :end :end
Cylinder: start -19.60 -0.40 0 end -19.60 -0.40 1.10 radius 0.2 texture: color 0.99 0.31 0.75 :end :end
Sphere: centre -19.60 0.40 0.30 radius 0.3 texture: color 0.37 0.93 0.40 :end :end
Cylinder: start -19.60 1.20 0 end -19.60 1.20 0.70 radius 0.2 texture: color 0.45 0.85 0.55 :end :end
Sphere: centre -19.60 2.00 0.48 radius 0.3 texture: color 0.52 0.78 0.70 :end :end
Cylinder: start -19.60 2.80 0 end -19.60 2.80 1.30 radius 0.2 texture: color 0.60 0.70 0.85 :end :end
Sphere: centre -19.60 3.60 0.36 radius 0.3 texture: color 0.68 0.62 0.50 :end :end
Cylinder: start -19.60 4.40 0 end -19.60 4.40 0.90 radius 0.2 texture: color 0.75 0.54 0.65 :end :end
Sphere: centre -19.60 5.20 0.54 radius 0.3 texture: color 0.83 0.47 0.80 :end :end
Cylinder: start -19.60 6.00 0 end -19.60 6.00 0.50 radius 0.2 texture: color 0.91 0.39 0.45 :end :end
Sphere: centre -19.60 6.80 0.42 radius 0.3 texture: color 0.99 0.31 0.60 :end :end
Cylinder: start -19.60 7.60 0 end -19.60 7.60 1.10 radius 0.2 texture: color 0.36 0.94 0.75 :end :end
Sphere: centre -19.60 8.40 0.30 radius 0.3 texture: color 0.44 0.86 0.40 :end :end
Cylinder: start -19.60 9.20 0 end -19.60 9.20 0.70 radius 0.2 texture: color 0.52 0.78 0.55 :end :end
Sphere: centre -19.60 10.00 0.48 radius 0.3 texture: color 0.59 0.71 0.70 :end :end
Cylinder: start -19.60 10.80 0 end -19.60 10.80 1.30 radius 0.2 texture: color 0.67 0.63 0.85 :end :end
Sphere: centre -19.60 11.60 0.36 radius 0.3 texture: color 0.75 0.55 0.50 :end :end
Cylinder: start -19.60 12.40 0 end -19.60 12.40 0.90 radius 0.2 texture: color 0.82 0.47 0.65 :end :end
Sphere: centre -19.60 13.20 0.54 radius 0.3 texture: color 0.90 0.40 0.80 :end :end
Cylinder: start -19.60 14.00 0 end -19.60 14.00 0.50 radius 0.2 texture: color 0.98 0.32 0.45 :end :end
Sphere: centre -19.60 14.80 0.42 radius 0.3 texture: color 0.36 0.94 0.60 :end :end
Cylinder: start -19.60 15.60 0 end -19.60 15.60 1.10 radius 0.2 texture: color 0.43 0.87 0.75 :end :end
Sphere: centre -19.60 16.40 0.30 radius 0.3 texture: color 0.51 0.79 0.40 :end :end
Cylinder: start -19.60 17.20 0 end -19.60 17.20 0.70 radius 0.2 texture: color 0.59 0.71 0.55 :end :end
Sphere: centre -19.60 18.00 0.48 radius 0.3 texture: color 0.66 0.64 0.70 :end :end
Cylinder: start -19.60 18.80 0 end -19.60 18.80 1.30 radius 0.2 texture: color 0.74 0.56 0.85 :end :end
Sphere: centre -19.60 19.60 0.36 radius 0.3 texture: color 0.82 0.48 0.50 :end :end
Cylinder: start -19.60 20.40 0 end -19.60 20.40 0.90 radius 0.2 texture: color 0.90 0.41 0.65 :end :end
Sphere: centre -19.60 21.20 0.54 radius 0.3 texture: color 0.97 0.33 0.80 :end :end
Cylinder: start -19.60 22.00 0 end -19.60 22.00 0.50 radius 0.2 texture: color 0.35 0.95 0.45 :end :end
Sphere: centre -19.60 22.80 0.42 radius 0.3 texture: color 0.43 0.87 0.60 :end :end
Cylinder: start -19.60 23.60 0 end -19.60 23.60 1.10 radius 0.2 texture: color 0.50 0.80 0.75 :end :end
Sphere: centre -19.60 24.40 0.30 radius 0.3 texture: color 0.58 0.72 0.40 :end :end
Cylinder: start -19.60 25.20 0 end -19.60 25.20 0.70 radius 0.2 texture: color 0.66 0.64 0.55 :end :end
Sphere: centre -19.60 26.00 0.48 radius 0.3 texture: color 0.73 0.57 0.70 :end :end
Cylinder: start -19.60 26.80 0 end -19.60 26.80 1.30 radius 0.2 texture: color 0.81 0.49 0.85 :end :end
Sphere: centre -19.60 27.60 0.36 radius 0.3 texture: color 0.89 0.41 0.50 :end :end
Cylinder: start -19.60 28.40 0 end -19.60 28.40 0.90 radius 0.2 texture: color 0.96 0.34 0.65 :end :end
Sphere: centre -19.60 29.20 0.54 radius 0.3 texture: color 0.34 0.96 0.80 :end :end
Cylinder: start -19.60 30.00 0 end -19.60 30.00 0.50 radius 0.2 texture: color 0.42 0.88 0.45 :end :end
Sphere: centre -19.60 30.80 0.42 radius 0.3 texture: color 0.50 0.80 0.60 :end :end
Cylinder: start -19.60 31.60 0 end -19.60 31.60 1.10 radius 0.2 texture: color 0.57 0.73 0.75 :end :end
Box: corners -19.05 -7.85 0 -18.55 -7.35 1.00 texture: color 0.56 0.74 0.75 :end :end
Cone: start -18.80 -6.80 0 end -18.80 -6.80 0.50 radius start 0.3 end 0 texture: color 0.64 0.66 0.40 :end :end
Box: corners -19.05 -6.25 0 -18.55 -5.75 0.60 texture: color 0.71 0.59 0.55 :end :end
Cone: start -18.80 -5.20 0 end -18.80 -5.20 1.10 radius start 0.3 end 0 texture: color 0.79 0.51 0.70 :end :end
Box: corners -19.05 -4.65 0 -18.55 -4.15 1.20 texture: color 0.87 0.43 0.85 :end :end
Cone: start -18.80 -3.60 0 end -18.80 -3.60 0.70 radius start 0.3 end 0 texture: color 0.94 0.36 0.50 :end :end
Box: corners -19.05 -3.05 0 -18.55 -2.55 0.80 texture: color 0.32 0.98 0.65 :end :end
Cone: start -18.80 -2.00 0 end -18.80 -2.00 1.30 radius start 0.3 end 0 texture: color 0.40 0.90 0.80 :end :end
Box: corners -19.05 -1.45 0 -18.55 -0.95 0.40 texture: color 0.47 0.82 0.45 :end :end
Cone: start -18.80 -0.40 0 end -18.80 -0.40 0.90 radius start 0.3 end 0 texture: color 0.55 0.75 0.60 :end :end
Box: corners -19.05 0.15 0 -18.55 0.65 1.00 texture: color 0.63 0.67 0.75 :end :end
Cone: start -18.80 1.20 0 end -18.80 1.20 0.50 radius start 0.3 end 0 texture: color 0.71 0.59 0.40 :end :end
Box: corners -19.05 1.75 0 -18.55 2.25 0.60 texture: color 0.78 0.52 0.55 :end :end
Cone: start -18.80 2.80 0 end -18.80 2.80 1.10 radius start 0.3 end 0 texture: color 0.86 0.44 0.70 :end :end
Box: corners -19.05 3.35 0 -18.55 3.85 1.20 texture: color 0.94 0.36 0.85 :end :end
Cone: start -18.80 4.40 0 end -18.80 4.40 0.70 radius start 0.3 end 0 texture: color 0.31 0.99 0.50 :end :end
Box: corners -19.05 4.95 0 -18.55 5.45 0.80 texture: color 0.39 0.91 0.65 :end :end
Cone: start -18.80 6.00 0 end -18.80 6.00 1.30 radius start 0.3 end 0 texture: color 0.47 0.83 0.80 :end :end
Box: corners -19.05 6.55 0 -18.55 7.05 0.40 texture: color 0.54 0.75 0.45 :end :end
Cone: start -18.80 7.60 0 end -18.80 7.60 0.90 radius start 0.3 end 0 texture: color 0.62 0.68 0.60 :end :end
Box: corners -19.05 8.15 0 -18.55 8.65 1.00 texture: color 0.70 0.60 0.75 :end :end
Cone: start -18.80 9.20 0 end -18.80 9.20 0.50 radius start 0.3 end 0 texture: color 0.78 0.52 0.40 :end :end
Box: corners -19.05 9.75 0 -18.55 10.25 0.60 texture: color 0.85 0.45 0.55 :end :end
Cone: start -18.80 10.80 0 end -18.80 10.80 1.10 radius start 0.3 end 0 texture: color 0.93 0.37 0.70 :end :end
Box: corners -19.05 11.35 0 -18.55 11.85 1.20 texture: color 0.31 0.99 0.85 :end :end
Cone: start -18.80 12.40 0 end -18.80 12.40 0.70 radius start 0.3 end 0 texture: color 0.38 0.92 0.50 :end :end
Box: corners -19.05 12.95 0 -18.55 13.45 0.80 texture: color 0.46 0.84 0.65 :end :end
Cone: start -18.80 14.00 0 end -18.80 14.00 1.30 radius start 0.3 end 0 texture: color 0.54 0.76 0.80 :end :end
Box: corners -19.05 14.55 0 -18.55 15.05 0.40 texture: color 0.61 0.69 0.45 :end :end
Cone: start -18.80 15.60 0 end -18.80 15.60 0.90 radius start 0.3 end 0 texture: color 0.69 0.61 0.60 :end :end
Box: corners -19.05 16.15 0 -18.55 16.65 1.00 texture: color 0.77 0.53 0.75 :end :end
Cone: start -18.80 17.20 0 end -18.80 17.20 0.50 radius start 0.3 end 0 texture: color 0.85 0.45 0.40 :end :end
Box: corners -19.05 17.75 0 -18.55 18.25 0.60 texture: color 0.92 0.38 0.55 :end :end
Cone: start -18.80 18.80 0 end -18.80 18.80 1.10 radius start 0.3 end 0 texture: color 0.30 1.00 0.70 :end :end
Box: corners -19.05 19.35 0 -18.55 19.85 1.20 texture: color 0.38 0.92 0.85 :end :end
Cone: start -18.80 20.40 0 end -18.80 20.40 0.70 radius start 0.3 end 0 texture: color 0.45 0.85 0.50 :end :end
Box: corners -19.05 20.95 0 -18.55 21.45 0.80 texture: color 0.53 0.77 0.65 :end :end
Cone: start -18.80 22.00 0 end -18.80 22.00 1.30 radius start 0.3 end 0 texture: color 0.61 0.69 0.80 :end :end
Box: corners -19.05 22.55 0 -18.55 23.05 0.40 texture: color 0.69 0.61 0.45 :end :end
Cone: start -18.80 23.60 0 end -18.80 23.60 0.90 radius start 0.3 end 0 texture: color 0.76 0.54 0.60 :end :end
Box: corners -19.05 24.15 0 -18.55 24.65 1.00 texture: color 0.84 0.46 0.75 :end :end
Cone: start -18.80 25.20 0 end -18.80 25.20 0.50 radius start 0.3 end 0 texture: color 0.92 0.38 0.40 :end :end
Box: corners -19.05 25.75 0 -18.55 26.25 0.60 texture: color 0.99 0.31 0.55 :end :end
Cone: start -18.80 26.80 0 end -18.80 26.80 1.10 radius start 0.3 end 0 texture: color 0.37 0.93 0.70 :end :end
Box: corners -19.05 27.35 0 -18.55 27.85 1.20 texture: color 0.45 0.85 0.85 :end :end
Cone: start -18.80 28.40 0 end -18.80 28.40 0.70 radius start 0.3 end 0 texture: color 0.52 0.78 0.50 :end :end
Box: corners -19.05 28.95 0 -18.55 29.45 0.80 texture: color 0.60 0.70 0.65 :end :end
Cone: start -18.80 30.00 0 end -18.80 30.00 1.30 radius start 0.3 end 0 texture: color 0.68 0.62 0.80 :end :end
Box: corners -19.05 30.55 0 -18.55 31.05 0.40 texture: color 0.75 0.54 0.45 :end :end
Cone: start -18.80 31.60 0 end -18.80 31.60 0.90 radius start 0.3 end 0 texture: color 0.83 0.47 0.60 :end :end
Cylinder: start -18.00 -7.60 0 end -18.00 -7.60 0.80 radius 0.2 texture: color 0.82 0.48 0.60 :end :end
Sphere: centre -18.00 -6.80 0.51 radius 0.3 texture: color 0.90 0.41 0.75 :end :end
Cylinder: start -18.00 -6.00 0 end -18.00 -6.00 0.40 radius 0.2 texture: color 0.97 0.33 0.40 :end :end
Sphere: centre -18.00 -5.20 0.39 radius 0.3 texture: color 0.35 0.95 0.55 :end :end
Cylinder: start -18.00 -4.40 0 end -18.00 -4.40 1.00 radius 0.2 texture: color 0.43 0.87 0.70 :end :end
Sphere: centre -18.00 -3.60 0.57 radius 0.3 texture: color 0.50 0.80 0.85 :end :end
Cylinder: start -18.00 -2.80 0 end -18.00 -2.80 0.60 radius 0.2 texture: color 0.58 0.72 0.50 :end :end
Sphere: centre -18.00 -2.00 0.45 radius 0.3 texture: color 0.66 0.64 0.65 :end :end
Cylinder: start -18.00 -1.20 0 end -18.00 -1.20 1.20 radius 0.2 texture: color 0.73 0.57 0.80 :end :end
Sphere: centre -18.00 -0.40 0.33 radius 0.3 texture: color 0.81 0.49 0.45 :end :end
Cylinder: start -18.00 0.40 0 end -18.00 0.40 0.80 radius 0.2 texture: color 0.89 0.41 0.60 :end :end
Sphere: centre -18.00 1.20 0.51 radius 0.3 texture: color 0.96 0.34 0.75 :end :end
Cylinder: start -18.00 2.00 0 end -18.00 2.00 0.40 radius 0.2 texture: color 0.34 0.96 0.40 :end :end
Sphere: centre -18.00 2.80 0.39 radius 0.3 texture: color 0.42 0.88 0.55 :end :end
Cylinder: start -18.00 3.60 0 end -18.00 3.60 1.00 radius 0.2 texture: color 0.50 0.80 0.70 :end :end
Sphere: centre -18.00 4.40 0.57 radius 0.3 texture: color 0.57 0.73 0.85 :end :end
Cylinder: start -18.00 5.20 0 end -18.00 5.20 0.60 radius 0.2 texture: color 0.65 0.65 0.50 :end :end
Sphere: centre -18.00 6.00 0.45 radius 0.3 texture: color 0.73 0.57 0.65 :end :end
Cylinder: start -18.00 6.80 0 end -18.00 6.80 1.20 radius 0.2 texture: color 0.80 0.50 0.80 :end :end
Sphere: centre -18.00 7.60 0.33 radius 0.3 texture: color 0.88 0.42 0.45 :end :end
Cylinder: start -18.00 8.40 0 end -18.00 8.40 0.80 radius 0.2 texture: color 0.96 0.34 0.60 :end :end
Sphere: centre -18.00 9.20 0.51 radius 0.3 texture: color 0.33 0.96 0.75 :end :end
Cylinder: start -18.00 10.00 0 end -18.00 10.00 0.40 radius 0.2 texture: color 0.41 0.89 0.40 :end :end
Sphere: centre -18.00 10.80 0.39 radius 0.3 texture: color 0.49 0.81 0.55 :end :end
Cylinder: start -18.00 11.60 0 end -18.00 11.60 1.00 radius 0.2 texture: color 0.57 0.73 0.70 :end :end
Sphere: centre -18.00 12.40 0.57 radius 0.3 texture: color 0.64 0.66 0.85 :end :end
Cylinder: start -18.00 13.20 0 end -18.00 13.20 0.60 radius 0.2 texture: color 0.72 0.58 0.50 :end :end
Sphere: centre -18.00 14.00 0.45 radius 0.3 texture: color 0.80 0.50 0.65 :end :end
Cylinder: start -18.00 14.80 0 end -18.00 14.80 1.20 radius 0.2 texture: color 0.87 0.43 0.80 :end :end
Sphere: centre -18.00 15.60 0.33 radius 0.3 texture: color 0.95 0.35 0.45 :end :end
Cylinder: start -18.00 16.40 0 end -18.00 16.40 0.80 radius 0.2 texture: color 0.33 0.97 0.60 :end :end
Sphere: centre -18.00 17.20 0.51 radius 0.3 texture: color 0.40 0.90 0.75 :end :end
Cylinder: start -18.00 18.00 0 end -18.00 18.00 0.40 radius 0.2 texture: color 0.48 0.82 0.40 :end :end
Sphere: centre -18.00 18.80 0.39 radius 0.3 texture: color 0.56 0.74 0.55 :end :end
Cylinder: start -18.00 19.60 0 end -18.00 19.60 1.00 radius 0.2 texture: color 0.64 0.66 0.70 :end :end
Sphere: centre -18.00 20.40 0.57 radius 0.3 texture: color 0.71 0.59 0.85 :end :end
Cylinder: start -18.00 21.20 0 end -18.00 21.20 0.60 radius 0.2 texture: color 0.79 0.51 0.50 :end :end
Sphere: centre -18.00 22.00 0.45 radius 0.3 texture: color 0.87 0.43 0.65 :end :end
Cylinder: start -18.00 22.80 0 end -18.00 22.80 1.20 radius 0.2 texture: color 0.94 0.36 0.80 :end :end
Sphere: centre -18.00 23.60 0.33 radius 0.3 texture: color 0.32 0.98 0.45 :end :end
Cylinder: start -18.00 24.40 0 end -18.00 24.40 0.80 radius 0.2 texture: color 0.40 0.90 0.60 :end :end
Sphere: centre -18.00 25.20 0.51 radius 0.3 texture: color 0.47 0.82 0.75 :end :end
Cylinder: start -18.00 26.00 0 end -18.00 26.00 0.40 radius 0.2 texture: color 0.55 0.75 0.40 :end :end
Sphere: centre -18.00 26.80 0.39 radius 0.3 texture: color 0.63 0.67 0.55 :end :end
Cylinder: start -18.00 27.60 0 end -18.00 27.60 1.00 radius 0.2 texture: color 0.71 0.59 0.70 :end :end
Sphere: centre -18.00 28.40 0.57 radius 0.3 texture: color 0.78 0.52 0.85 :end :end
Cylinder: start -18.00 29.20 0 end -18.00 29.20 0.60 radius 0.2 texture: color 0.86 0.44 0.50 :end :end
Sphere: centre -18.00 30.00 0.45 radius 0.3 texture: color 0.94 0.36 0.65 :end :end
Cylinder: start -18.00 30.80 0 end -18.00 30.80 1.20 radius 0.2 texture: color 0.31 0.99 0.80 :end :end
Sphere: centre -18.00 31.60 0.33 radius 0.3 texture: color 0.39 0.91 0.45 :end :end
Cone: start -17.20 -7.60 0 end -17.20 -7.60 0.60 radius start 0.3 end 0 texture: color 0.38 0.92 0.45 :end :end
Box: corners -17.45 -7.05 0 -16.95 -6.55 0.70 texture: color 0.45 0.85 0.60 :end :end
Cone: start -17.20 -6.00 0 end -17.20 -6.00 1.20 radius start 0.3 end 0 texture: color 0.53 0.77 0.75 :end :end
Box: corners -17.45 -5.45 0 -16.95 -4.95 0.30 texture: color 0.61 0.69 0.40 :end :end
Cone: start -17.20 -4.40 0 end -17.20 -4.40 0.80 radius start 0.3 end 0 texture: color 0.69 0.61 0.55 :end :end
Box: corners -17.45 -3.85 0 -16.95 -3.35 0.90 texture: color 0.76 0.54 0.70 :end :end
Cone: start -17.20 -2.80 0 end -17.20 -2.80 1.40 radius start 0.3 end 0 texture: color 0.84 0.46 0.85 :end :end
Box: corners -17.45 -2.25 0 -16.95 -1.75 0.50 texture: color 0.92 0.38 0.50 :end :end
Cone: start -17.20 -1.20 0 end -17.20 -1.20 1.00 radius start 0.3 end 0 texture: color 0.99 0.31 0.65 :end :end
Box: corners -17.45 -0.65 0 -16.95 -0.15 1.10 texture: color 0.37 0.93 0.80 :end :end
Cone: start -17.20 0.40 0 end -17.20 0.40 0.60 radius start 0.3 end 0 texture: color 0.45 0.85 0.45 :end :end
Box: corners -17.45 0.95 0 -16.95 1.45 0.70 texture: color 0.52 0.78 0.60 :end :end
Cone: start -17.20 2.00 0 end -17.20 2.00 1.20 radius start 0.3 end 0 texture: color 0.60 0.70 0.75 :end :end
Box: corners -17.45 2.55 0 -16.95 3.05 0.30 texture: color 0.68 0.62 0.40 :end :end
Cone: start -17.20 3.60 0 end -17.20 3.60 0.80 radius start 0.3 end 0 texture: color 0.75 0.54 0.55 :end :end
Box: corners -17.45 4.15 0 -16.95 4.65 0.90 texture: color 0.83 0.47 0.70 :end :end
Cone: start -17.20 5.20 0 end -17.20 5.20 1.40 radius start 0.3 end 0 texture: color 0.91 0.39 0.85 :end :end
Box: corners -17.45 5.75 0 -16.95 6.25 0.50 texture: color 0.99 0.31 0.50 :end :end
Cone: start -17.20 6.80 0 end -17.20 6.80 1.00 radius start 0.3 end 0 texture: color 0.36 0.94 0.65 :end :end
Box: corners -17.45 7.35 0 -16.95 7.85 1.10 texture: color 0.44 0.86 0.80 :end :end
Cone: start -17.20 8.40 0 end -17.20 8.40 0.60 radius start 0.3 end 0 texture: color 0.52 0.78 0.45 :end :end
Box: corners -17.45 8.95 0 -16.95 9.45 0.70 texture: color 0.59 0.71 0.60 :end :end
Cone: start -17.20 10.00 0 end -17.20 10.00 1.20 radius start 0.3 end 0 texture: color 0.67 0.63 0.75 :end :end
Box: corners -17.45 10.55 0 -16.95 11.05 0.30 texture: color 0.75 0.55 0.40 :end :end
Cone: start -17.20 11.60 0 end -17.20 11.60 0.80 radius start 0.3 end 0 texture: color 0.82 0.47 0.55 :end :end
Box: corners -17.45 12.15 0 -16.95 12.65 0.90 texture: color 0.90 0.40 0.70 :end :end
Cone: start -17.20 13.20 0 end -17.20 13.20 1.40 radius start 0.3 end 0 texture: color 0.98 0.32 0.85 :end :end
Box: corners -17.45 13.75 0 -16.95 14.25 0.50 texture: color 0.36 0.94 0.50 :end :end
Cone: start -17.20 14.80 0 end -17.20 14.80 1.00 radius start 0.3 end 0 texture: color 0.43 0.87 0.65 :end :end
Box: corners -17.45 15.35 0 -16.95 15.85 1.10 texture: color 0.51 0.79 0.80 :end :end
Cone: start -17.20 16.40 0 end -17.20 16.40 0.60 radius start 0.3 end 0 texture: color 0.59 0.71 0.45 :end :end
Box: corners -17.45 16.95 0 -16.95 17.45 0.70 texture: color 0.66 0.64 0.60 :end :end
Cone: start -17.20 18.00 0 end -17.20 18.00 1.20 radius start 0.3 end 0 texture: color 0.74 0.56 0.75 :end :end
Box: corners -17.45 18.55 0 -16.95 19.05 0.30 texture: color 0.82 0.48 0.40 :end :end
Cone: start -17.20 19.60 0 end -17.20 19.60 0.80 radius start 0.3 end 0 texture: color 0.90 0.41 0.55 :end :end
Box: corners -17.45 20.15 0 -16.95 20.65 0.90 texture: color 0.97 0.33 0.70 :end :end
Cone: start -17.20 21.20 0 end -17.20 21.20 1.40 radius start 0.3 end 0 texture: color 0.35 0.95 0.85 :end :end
Box: corners -17.45 21.75 0 -16.95 22.25 0.50 texture: color 0.43 0.87 0.50 :end :end
Cone: start -17.20 22.80 0 end -17.20 22.80 1.00 radius start 0.3 end 0 texture: color 0.50 0.80 0.65 :end :end
Box: corners -17.45 23.35 0 -16.95 23.85 1.10 texture: color 0.58 0.72 0.80 :end :end
Cone: start -17.20 24.40 0 end -17.20 24.40 0.60 radius start 0.3 end 0 texture: color 0.66 0.64 0.45 :end :end
Box: corners -17.45 24.95 0 -16.95 25.45 0.70 texture: color 0.73 0.57 0.60 :end :end
Cone: start -17.20 26.00 0 end -17.20 26.00 1.20 radius start 0.3 end 0 texture: color 0.81 0.49 0.75 :end :end
Box: corners -17.45 26.55 0 -16.95 27.05 0.30 texture: color 0.89 0.41 0.40 :end :end
Cone: start -17.20 27.60 0 end -17.20 27.60 0.80 radius start 0.3 end 0 texture: color 0.96 0.34 0.55 :end :end
Box: corners -17.45 28.15 0 -16.95 28.65 0.90 texture: color 0.34 0.96 0.70 :end :end
Cone: start -17.20 29.20 0 end -17.20 29.20 1.40 radius start 0.3 end 0 texture: color 0.42 0.88 0.85 :end :end
Box: corners -17.45 29.75 0 -16.95 30.25 0.50 texture: color 0.50 0.80 0.50 :end :end
Cone: start -17.20 30.80 0 end -17.20 30.80 1.00 radius start 0.3 end 0 texture: color 0.57 0.73 0.65 :end :end
Box: corners -17.45 31.35 0 -16.95 31.85 1.10 texture: color 0.65 0.65 0.80 :end :end
Sphere: centre -16.40 -7.60 0.54 radius 0.3 texture: color 0.64 0.66 0.80 :end :end
Cylinder: start -16.40 -6.80 0 end -16.40 -6.80 0.50 radius 0.2 texture: color 0.71 0.59 0.45 :end :end
Sphere: centre -16.40 -6.00 0.42 radius 0.3 texture: color 0.79 0.51 0.60 :end :end
Cylinder: start -16.40 -5.20 0 end -16.40 -5.20 1.10 radius 0.2 texture: color 0.87 0.43 0.75 :end :end
Sphere: centre -16.40 -4.40 0.30 radius 0.3 texture: color 0.94 0.36 0.40 :end :end
Cylinder: start -16.40 -3.60 0 end -16.40 -3.60 0.70 radius 0.2 texture: color 0.32 0.98 0.55 :end :end
Sphere: centre -16.40 -2.80 0.48 radius 0.3 texture: color 0.40 0.90 0.70 :end :end
Cylinder: start -16.40 -2.00 0 end -16.40 -2.00 1.30 radius 0.2 texture: color 0.47 0.82 0.85 :end :end
Sphere: centre -16.40 -1.20 0.36 radius 0.3 texture: color 0.55 0.75 0.50 :end :end
Cylinder: start -16.40 -0.40 0 end -16.40 -0.40 0.90 radius 0.2 texture: color 0.63 0.67 0.65 :end :end
Sphere: centre -16.40 0.40 0.54 radius 0.3 texture: color 0.71 0.59 0.80 :end :end
Cylinder: start -16.40 1.20 0 end -16.40 1.20 0.50 radius 0.2 texture: color 0.78 0.52 0.45 :end :end
Sphere: centre -16.40 2.00 0.42 radius 0.3 texture: color 0.86 0.44 0.60 :end :end
Cylinder: start -16.40 2.80 0 end -16.40 2.80 1.10 radius 0.2 texture: color 0.94 0.36 0.75 :end :end
Sphere: centre -16.40 3.60 0.30 radius 0.3 texture: color 0.31 0.99 0.40 :end :end
Cylinder: start -16.40 4.40 0 end -16.40 4.40 0.70 radius 0.2 texture: color 0.39 0.91 0.55 :end :end
Sphere: centre -16.40 5.20 0.48 radius 0.3 texture: color 0.47 0.83 0.70 :end :end
Cylinder: start -16.40 6.00 0 end -16.40 6.00 1.30 radius 0.2 texture: color 0.54 0.75 0.85 :end :end
Sphere: centre -16.40 6.80 0.36 radius 0.3 texture: color 0.62 0.68 0.50 :end :end
Cylinder: start -16.40 7.60 0 end -16.40 7.60 0.90 radius 0.2 texture: color 0.70 0.60 0.65 :end :end
Sphere: centre -16.40 8.40 0.54 radius 0.3 texture: color 0.78 0.52 0.80 :end :end
Cylinder: start -16.40 9.20 0 end -16.40 9.20 0.50 radius 0.2 texture: color 0.85 0.45 0.45 :end :end
Sphere: centre -16.40 10.00 0.42 radius 0.3 texture: color 0.93 0.37 0.60 :end :end
Cylinder: start -16.40 10.80 0 end -16.40 10.80 1.10 radius 0.2 texture: color 0.31 0.99 0.75 :end :end
Sphere: centre -16.40 11.60 0.30 radius 0.3 texture: color 0.38 0.92 0.40 :end :end
Cylinder: start -16.40 12.40 0 end -16.40 12.40 0.70 radius 0.2 texture: color 0.46 0.84 0.55 :end :end
Sphere: centre -16.40 13.20 0.48 radius 0.3 texture: color 0.54 0.76 0.70 :end :end
Cylinder: start -16.40 14.00 0 end -16.40 14.00 1.30 radius 0.2 texture: color 0.61 0.69 0.85 :end :end
Sphere: centre -16.40 14.80 0.36 radius 0.3 texture: color 0.69 0.61 0.50 :end :end
Cylinder: start -16.40 15.60 0 end -16.40 15.60 0.90 radius 0.2 texture: color 0.77 0.53 0.65 :end :end
Sphere: centre -16.40 16.40 0.54 radius 0.3 texture: color 0.85 0.45 0.80 :end :end
Cylinder: start -16.40 17.20 0 end -16.40 17.20 0.50 radius 0.2 texture: color 0.92 0.38 0.45 :end :end
Sphere: centre -16.40 18.00 0.42 radius 0.3 texture: color 0.30 1.00 0.60 :end :end
Cylinder: start -16.40 18.80 0 end -16.40 18.80 1.10 radius 0.2 texture: color 0.38 0.92 0.75 :end :end
Sphere: centre -16.40 19.60 0.30 radius 0.3 texture: color 0.45 0.85 0.40 :end :end
Cylinder: start -16.40 20.40 0 end -16.40 20.40 0.70 radius 0.2 texture: color 0.53 0.77 0.55 :end :end
Sphere: centre -16.40 21.20 0.48 radius 0.3 texture: color 0.61 0.69 0.70 :end :end
Cylinder: start -16.40 22.00 0 end -16.40 22.00 1.30 radius 0.2 texture: color 0.69 0.61 0.85 :end :end
Sphere: centre -16.40 22.80 0.36 radius 0.3 texture: color 0.76 0.54 0.50 :end :end
Cylinder: start -16.40 23.60 0 end -16.40 23.60 0.90 radius 0.2 texture: color 0.84 0.46 0.65 :end :end
Sphere: centre -16.40 24.40 0.54 radius 0.3 texture: color 0.92 0.38 0.80 :end :end
Cylinder: start -16.40 25.20 0 end -16.40 25.20 0.50 radius 0.2 texture: color 0.99 0.31 0.45 :end :end
Sphere: centre -16.40 26.00 0.42 radius 0.3 texture: color 0.37 0.93 0.60 :end :end
Cylinder: start -16.40 26.80 0 end -16.40 26.80 1.10 radius 0.2 texture: color 0.45 0.85 0.75 :end :end
Sphere: centre -16.40 27.60 0.30 radius 0.3 texture: color 0.52 0.78 0.40 :end :end
Cylinder: start -16.40 28.40 0 end -16.40 28.40 0.70 radius 0.2 texture: color 0.60 0.70 0.55 :end :end
Sphere: centre -16.40 29.20 0.48 radius 0.3 texture: color 0.68 0.62 0.70 :end :end
Cylinder: start -16.40 30.00 0 end -16.40 30.00 1.30 radius 0.2 texture: color 0.75 0.54 0.85 :end :end
Sphere: centre -16.40 30.80 0.36 radius 0.3 texture: color 0.83 0.47 0.50 :end :end
Cylinder: start -16.40 31.60 0 end -16.40 31.60 0.90 radius 0.2 texture: color 0.91 0.39 0.65 :end :end
Box: corners -15.85 -7.85 0 -15.35 -7.35 0.80 texture: color 0.90 0.41 0.65 :end :end
Cone: start -15.60 -6.80 0 end -15.60 -6.80 1.30 radius start 0.3 end 0 texture: color 0.97 0.33 0.80 :end :end
Box: corners -15.85 -6.25 0 -15.35 -5.75 0.40 texture: color 0.35 0.95 0.45 :end :end
Cone: start -15.60 -5.20 0 end -15.60 -5.20 0.90 radius start 0.3 end 0 texture: color 0.43 0.87 0.60 :end :end
Box: corners -15.85 -4.65 0 -15.35 -4.15 1.00 texture: color 0.50 0.80 0.75 :end :end
Cone: start -15.60 -3.60 0 end -15.60 -3.60 0.50 radius start 0.3 end 0 texture: color 0.58 0.72 0.40 :end :end
Box: corners -15.85 -3.05 0 -15.35 -2.55 0.60 texture: color 0.66 0.64 0.55 :end :end
Cone: start -15.60 -2.00 0 end -15.60 -2.00 1.10 radius start 0.3 end 0 texture: color 0.73 0.57 0.70 :end :end
Box: corners -15.85 -1.45 0 -15.35 -0.95 1.20 texture: color 0.81 0.49 0.85 :end :end
Cone: start -15.60 -0.40 0 end -15.60 -0.40 0.70 radius start 0.3 end 0 texture: color 0.89 0.41 0.50 :end :end
Box: corners -15.85 0.15 0 -15.35 0.65 0.80 texture: color 0.96 0.34 0.65 :end :end
Cone: start -15.60 1.20 0 end -15.60 1.20 1.30 radius start 0.3 end 0 texture: color 0.34 0.96 0.80 :end :end
Box: corners -15.85 1.75 0 -15.35 2.25 0.40 texture: color 0.42 0.88 0.45 :end :end
Cone: start -15.60 2.80 0 end -15.60 2.80 0.90 radius start 0.3 end 0 texture: color 0.50 0.80 0.60 :end :end
Box: corners -15.85 3.35 0 -15.35 3.85 1.00 texture: color 0.57 0.73 0.75 :end :end
Cone: start -15.60 4.40 0 end -15.60 4.40 0.50 radius start 0.3 end 0 texture: color 0.65 0.65 0.40 :end :end
Box: corners -15.85 4.95 0 -15.35 5.45 0.60 texture: color 0.73 0.57 0.55 :end :end
Cone: start -15.60 6.00 0 end -15.60 6.00 1.10 radius start 0.3 end 0 texture: color 0.80 0.50 0.70 :end :end
Box: corners -15.85 6.55 0 -15.35 7.05 1.20 texture: color 0.88 0.42 0.85 :end :end
Cone: start -15.60 7.60 0 end -15.60 7.60 0.70 radius start 0.3 end 0 texture: color 0.96 0.34 0.50 :end :end
Box: corners -15.85 8.15 0 -15.35 8.65 0.80 texture: color 0.33 0.96 0.65 :end :end
Cone: start -15.60 9.20 0 end -15.60 9.20 1.30 radius start 0.3 end 0 texture: color 0.41 0.89 0.80 :end :end
Box: corners -15.85 9.75 0 -15.35 10.25 0.40 texture: color 0.49 0.81 0.45 :end :end
Cone: start -15.60 10.80 0 end -15.60 10.80 0.90 radius start 0.3 end 0 texture: color 0.57 0.73 0.60 :end :end
Box: corners -15.85 11.35 0 -15.35 11.85 1.00 texture: color 0.64 0.66 0.75 :end :end
Cone: start -15.60 12.40 0 end -15.60 12.40 0.50 radius start 0.3 end 0 texture: color 0.72 0.58 0.40 :end :end
Box: corners -15.85 12.95 0 -15.35 13.45 0.60 texture: color 0.80 0.50 0.55 :end :end
Cone: start -15.60 14.00 0 end -15.60 14.00 1.10 radius start 0.3 end 0 texture: color 0.87 0.43 0.70 :end :end
Box: corners -15.85 14.55 0 -15.35 15.05 1.20 texture: color 0.95 0.35 0.85 :end :end
Cone: start -15.60 15.60 0 end -15.60 15.60 0.70 radius start 0.3 end 0 texture: color 0.33 0.97 0.50 :end :end
Box: corners -15.85 16.15 0 -15.35 16.65 0.80 texture: color 0.40 0.90 0.65 :end :end
Cone: start -15.60 17.20 0 end -15.60 17.20 1.30 radius start 0.3 end 0 texture: color 0.48 0.82 0.80 :end :end
Box: corners -15.85 17.75 0 -15.35 18.25 0.40 texture: color 0.56 0.74 0.45 :end :end
Cone: start -15.60 18.80 0 end -15.60 18.80 0.90 radius start 0.3 end 0 texture: color 0.64 0.66 0.60 :end :end
Box: corners -15.85 19.35 0 -15.35 19.85 1.00 texture: color 0.71 0.59 0.75 :end :end
Cone: start -15.60 20.40 0 end -15.60 20.40 0.50 radius start 0.3 end 0 texture: color 0.79 0.51 0.40 :end :end
Box: corners -15.85 20.95 0 -15.35 21.45 0.60 texture: color 0.87 0.43 0.55 :end :end
Cone: start -15.60 22.00 0 end -15.60 22.00 1.10 radius start 0.3 end 0 texture: color 0.94 0.36 0.70 :end :end
Box: corners -15.85 22.55 0 -15.35 23.05 1.20 texture: color 0.32 0.98 0.85 :end :end
Cone: start -15.60 23.60 0 end -15.60 23.60 0.70 radius start 0.3 end 0 texture: color 0.40 0.90 0.50 :end :end
Box: corners -15.85 24.15 0 -15.35 24.65 0.80 texture: color 0.47 0.82 0.65 :end :end
Cone: start -15.60 25.20 0 end -15.60 25.20 1.30 radius start 0.3 end 0 texture: color 0.55 0.75 0.80 :end :end
Box: corners -15.85 25.75 0 -15.35 26.25 0.40 texture: color 0.63 0.67 0.45 :end :end
Cone: start -15.60 26.80 0 end -15.60 26.80 0.90 radius start 0.3 end 0 texture: color 0.71 0.59 0.60 :end :end
Box: corners -15.85 27.35 0 -15.35 27.85 1.00 texture: color 0.78 0.52 0.75 :end :end
Cone: start -15.60 28.40 0 end -15.60 28.40 0.50 radius start 0.3 end 0 texture: color 0.86 0.44 0.40 :end :end
Box: corners -15.85 28.95 0 -15.35 29.45 0.60 texture: color 0.94 0.36 0.55 :end :end
Cone: start -15.60 30.00 0 end -15.60 30.00 1.10 radius start 0.3 end 0 texture: color 0.31 0.99 0.70 :end :end
Box: corners -15.85 30.55 0 -15.35 31.05 1.20 texture: color 0.39 0.91 0.85 :end :end
Cone: start -15.60 31.60 0 end -15.60 31.60 0.70 radius start 0.3 end 0 texture: color 0.47 0.83 0.50 :end :end
Cylinder: start -14.80 -7.60 0 end -14.80 -7.60 0.60 radius 0.2 texture: color 0.45 0.85 0.50 :end :end
Sphere: centre -14.80 -6.80 0.45 radius 0.3 texture: color 0.53 0.77 0.65 :end :end
Cylinder: start -14.80 -6.00 0 end -14.80 -6.00 1.20 radius 0.2 texture: color 0.61 0.69 0.80 :end :end
Sphere: centre -14.80 -5.20 0.33 radius 0.3 texture: color 0.69 0.61 0.45 :end :end
Cylinder: start -14.80 -4.40 0 end -14.80 -4.40 0.80 radius 0.2 texture: color 0.76 0.54 0.60 :end :end
Sphere: centre -14.80 -3.60 0.51 radius 0.3 texture: color 0.84 0.46 0.75 :end :end
Cylinder: start -14.80 -2.80 0 end -14.80 -2.80 0.40 radius 0.2 texture: color 0.92 0.38 0.40 :end :end
Sphere: centre -14.80 -2.00 0.39 radius 0.3 texture: color 0.99 0.31 0.55 :end :end
Cylinder: start -14.80 -1.20 0 end -14.80 -1.20 1.00 radius 0.2 texture: color 0.37 0.93 0.70 :end :end
Sphere: centre -14.80 -0.40 0.57 radius 0.3 texture: color 0.45 0.85 0.85 :end :end
Cylinder: start -14.80 0.40 0 end -14.80 0.40 0.60 radius 0.2 texture: color 0.52 0.78 0.50 :end :end
Sphere: centre -14.80 1.20 0.45 radius 0.3 texture: color 0.60 0.70 0.65 :end :end
Cylinder: start -14.80 2.00 0 end -14.80 2.00 1.20 radius 0.2 texture: color 0.68 0.62 0.80 :end :end
Sphere: centre -14.80 2.80 0.33 radius 0.3 texture: color 0.75 0.54 0.45 :end :end
Cylinder: start -14.80 3.60 0 end -14.80 3.60 0.80 radius 0.2 texture: color 0.83 0.47 0.60 :end :end
Sphere: centre -14.80 4.40 0.51 radius 0.3 texture: color 0.91 0.39 0.75 :end :end
Cylinder: start -14.80 5.20 0 end -14.80 5.20 0.40 radius 0.2 texture: color 0.99 0.31 0.40 :end :end
Sphere: centre -14.80 6.00 0.39 radius 0.3 texture: color 0.36 0.94 0.55 :end :end
Cylinder: start -14.80 6.80 0 end -14.80 6.80 1.00 radius 0.2 texture: color 0.44 0.86 0.70 :end :end
Sphere: centre -14.80 7.60 0.57 radius 0.3 texture: color 0.52 0.78 0.85 :end :end
Cylinder: start -14.80 8.40 0 end -14.80 8.40 0.60 radius 0.2 texture: color 0.59 0.71 0.50 :end :end
Sphere: centre -14.80 9.20 0.45 radius 0.3 texture: color 0.67 0.63 0.65 :end :end
Cylinder: start -14.80 10.00 0 end -14.80 10.00 1.20 radius 0.2 texture: color 0.75 0.55 0.80 :end :end
Sphere: centre -14.80 10.80 0.33 radius 0.3 texture: color 0.82 0.47 0.45 :end :end
Cylinder: start -14.80 11.60 0 end -14.80 11.60 0.80 radius 0.2 texture: color 0.90 0.40 0.60 :end :end
Sphere: centre -14.80 12.40 0.51 radius 0.3 texture: color 0.98 0.32 0.75 :end :end
Cylinder: start -14.80 13.20 0 end -14.80 13.20 0.40 radius 0.2 texture: color 0.36 0.94 0.40 :end :end
Sphere: centre -14.80 14.00 0.39 radius 0.3 texture: color 0.43 0.87 0.55 :end :end
Cylinder: start -14.80 14.80 0 end -14.80 14.80 1.00 radius 0.2 texture: color 0.51 0.79 0.70 :end :end
Sphere: centre -14.80 15.60 0.57 radius 0.3 texture: color 0.59 0.71 0.85 :end :end
Cylinder: start -14.80 16.40 0 end -14.80 16.40 0.60 radius 0.2 texture: color 0.66 0.64 0.50 :end :end
Sphere: centre -14.80 17.20 0.45 radius 0.3 texture: color 0.74 0.56 0.65 :end :end
Cylinder: start -14.80 18.00 0 end -14.80 18.00 1.20 radius 0.2 texture: color 0.82 0.48 0.80 :end :end
Sphere: centre -14.80 18.80 0.33 radius 0.3 texture: color 0.90 0.41 0.45 :end :end
Cylinder: start -14.80 19.60 0 end -14.80 19.60 0.80 radius 0.2 texture: color 0.97 0.33 0.60 :end :end
Sphere: centre -14.80 20.40 0.51 radius 0.3 texture: color 0.35 0.95 0.75 :end :end
Cylinder: start -14.80 21.20 0 end -14.80 21.20 0.40 radius 0.2 texture: color 0.43 0.87 0.40 :end :end
Sphere: centre -14.80 22.00 0.39 radius 0.3 texture: color 0.50 0.80 0.55 :end :end
Cylinder: start -14.80 22.80 0 end -14.80 22.80 1.00 radius 0.2 texture: color 0.58 0.72 0.70 :end :end
Sphere: centre -14.80 23.60 0.57 radius 0.3 texture: color 0.66 0.64 0.85 :end :end
Cylinder: start -14.80 24.40 0 end -14.80 24.40 0.60 radius 0.2 texture: color 0.73 0.57 0.50 :end :end
Sphere: centre -14.80 25.20 0.45 radius 0.3 texture: color 0.81 0.49 0.65 :end :end
Cylinder: start -14.80 26.00 0 end -14.80 26.00 1.20 radius 0.2 texture: color 0.89 0.41 0.80 :end :end
Sphere: centre -14.80 26.80 0.33 radius 0.3 texture: color 0.96 0.34 0.45 :end :end
Cylinder: start -14.80 27.60 0 end -14.80 27.60 0.80 radius 0.2 texture: color 0.34 0.96 0.60 :end :end
Sphere: centre -14.80 28.40 0.51 radius 0.3 texture: color 0.42 0.88 0.75 :end :end
Cylinder: start -14.80 29.20 0 end -14.80 29.20 0.40 radius 0.2 texture: color 0.50 0.80 0.40 :end :end
Sphere: centre -14.80 30.00 0.39 radius 0.3 texture: color 0.57 0.73 0.55 :end :end
Cylinder: start -14.80 30.80 0 end -14.80 30.80 1.00 radius 0.2 texture: color 0.65 0.65 0.70 :end :end
Sphere: centre -14.80 31.60 0.57 radius 0.3 texture: color 0.73 0.57 0.85 :end :end
Cone: start -14.00 -7.60 0 end -14.00 -7.60 1.40 radius start 0.3 end 0 texture: color 0.71 0.59 0.85 :end :end
Box: corners -14.25 -7.05 0 -13.75 -6.55 0.50 texture: color 0.79 0.51 0.50 :end :end
Cone: start -14.00 -6.00 0 end -14.00 -6.00 1.00 radius start 0.3 end 0 texture: color 0.87 0.43 0.65 :end :end
Box: corners -14.25 -5.45 0 -13.75 -4.95 1.10 texture: color 0.94 0.36 0.80 :end :end
Cone: start -14.00 -4.40 0 end -14.00 -4.40 0.60 radius start 0.3 end 0 texture: color 0.32 0.98 0.45 :end :end
Box: corners -14.25 -3.85 0 -13.75 -3.35 0.70 texture: color 0.40 0.90 0.60 :end :end
Cone: start -14.00 -2.80 0 end -14.00 -2.80 1.20 radius start 0.3 end 0 texture: color 0.47 0.82 0.75 :end :end
Box: corners -14.25 -2.25 0 -13.75 -1.75 0.30 texture: color 0.55 0.75 0.40 :end :end
Cone: start -14.00 -1.20 0 end -14.00 -1.20 0.80 radius start 0.3 end 0 texture: color 0.63 0.67 0.55 :end :end
Box: corners -14.25 -0.65 0 -13.75 -0.15 0.90 texture: color 0.71 0.59 0.70 :end :end
Cone: start -14.00 0.40 0 end -14.00 0.40 1.40 radius start 0.3 end 0 texture: color 0.78 0.52 0.85 :end :end
Box: corners -14.25 0.95 0 -13.75 1.45 0.50 texture: color 0.86 0.44 0.50 :end :end
Cone: start -14.00 2.00 0 end -14.00 2.00 1.00 radius start 0.3 end 0 texture: color 0.94 0.36 0.65 :end :end
Box: corners -14.25 2.55 0 -13.75 3.05 1.10 texture: color 0.31 0.99 0.80 :end :end
Cone: start -14.00 3.60 0 end -14.00 3.60 0.60 radius start 0.3 end 0 texture: color 0.39 0.91 0.45 :end :end
Box: corners -14.25 4.15 0 -13.75 4.65 0.70 texture: color 0.47 0.83 0.60 :end :end
Cone: start -14.00 5.20 0 end -14.00 5.20 1.20 radius start 0.3 end 0 texture: color 0.54 0.75 0.75 :end :end
Box: corners -14.25 5.75 0 -13.75 6.25 0.30 texture: color 0.62 0.68 0.40 :end :end
Cone: start -14.00 6.80 0 end -14.00 6.80 0.80 radius start 0.3 end 0 texture: color 0.70 0.60 0.55 :end :end
Box: corners -14.25 7.35 0 -13.75 7.85 0.90 texture: color 0.78 0.52 0.70 :end :end
Cone: start -14.00 8.40 0 end -14.00 8.40 1.40 radius start 0.3 end 0 texture: color 0.85 0.45 0.85 :end :end
Box: corners -14.25 8.95 0 -13.75 9.45 0.50 texture: color 0.93 0.37 0.50 :end :end
Cone: start -14.00 10.00 0 end -14.00 10.00 1.00 radius start 0.3 end 0 texture: color 0.31 0.99 0.65 :end :end
Box: corners -14.25 10.55 0 -13.75 11.05 1.10 texture: color 0.38 0.92 0.80 :end :end
Cone: start -14.00 11.60 0 end -14.00 11.60 0.60 radius start 0.3 end 0 texture: color 0.46 0.84 0.45 :end :end
Box: corners -14.25 12.15 0 -13.75 12.65 0.70 texture: color 0.54 0.76 0.60 :end :end
Cone: start -14.00 13.20 0 end -14.00 13.20 1.20 radius start 0.3 end 0 texture: color 0.61 0.69 0.75 :end :end
Box: corners -14.25 13.75 0 -13.75 14.25 0.30 texture: color 0.69 0.61 0.40 :end :end
Cone: start -14.00 14.80 0 end -14.00 14.80 0.80 radius start 0.3 end 0 texture: color 0.77 0.53 0.55 :end :end
Box: corners -14.25 15.35 0 -13.75 15.85 0.90 texture: color 0.85 0.45 0.70 :end :end
Cone: start -14.00 16.40 0 end -14.00 16.40 1.40 radius start 0.3 end 0 texture: color 0.92 0.38 0.85 :end :end
Box: corners -14.25 16.95 0 -13.75 17.45 0.50 texture: color 0.30 1.00 0.50 :end :end
Cone: start -14.00 18.00 0 end -14.00 18.00 1.00 radius start 0.3 end 0 texture: color 0.38 0.92 0.65 :end :end
Box: corners -14.25 18.55 0 -13.75 19.05 1.10 texture: color 0.45 0.85 0.80 :end :end
Cone: start -14.00 19.60 0 end -14.00 19.60 0.60 radius start 0.3 end 0 texture: color 0.53 0.77 0.45 :end :end
Box: corners -14.25 20.15 0 -13.75 20.65 0.70 texture: color 0.61 0.69 0.60 :end :end
Cone: start -14.00 21.20 0 end -14.00 21.20 1.20 radius start 0.3 end 0 texture: color 0.69 0.61 0.75 :end :end
Box: corners -14.25 21.75 0 -13.75 22.25 0.30 texture: color 0.76 0.54 0.40 :end :end
Cone: start -14.00 22.80 0 end -14.00 22.80 0.80 radius start 0.3 end 0 texture: color 0.84 0.46 0.55 :end :end
Box: corners -14.25 23.35 0 -13.75 23.85 0.90 texture: color 0.92 0.38 0.70 :end :end
Cone: start -14.00 24.40 0 end -14.00 24.40 1.40 radius start 0.3 end 0 texture: color 0.99 0.31 0.85 :end :end
Box: corners -14.25 24.95 0 -13.75 25.45 0.50 texture: color 0.37 0.93 0.50 :end :end
Cone: start -14.00 26.00 0 end -14.00 26.00 1.00 radius start 0.3 end 0 texture: color 0.45 0.85 0.65 :end :end
Box: corners -14.25 26.55 0 -13.75 27.05 1.10 texture: color 0.52 0.78 0.80 :end :end
Cone: start -14.00 27.60 0 end -14.00 27.60 0.60 radius start 0.3 end 0 texture: color 0.60 0.70 0.45 :end :end
Box: corners -14.25 28.15 0 -13.75 28.65 0.70 texture: color 0.68 0.62 0.60 :end :end
Cone: start -14.00 29.20 0 end -14.00 29.20 1.20 radius start 0.3 end 0 texture: color 0.75 0.54 0.75 :end :end
Box: corners -14.25 29.75 0 -13.75 30.25 0.30 texture: color 0.83 0.47 0.40 :end :end
Cone: start -14.00 30.80 0 end -14.00 30.80 0.80 radius start 0.3 end 0 texture: color 0.91 0.39 0.55 :end :end
Box: corners -14.25 31.35 0 -13.75 31.85 0.90 texture: color 0.99 0.31 0.70 :end :end
Sphere: centre -13.20 -7.60 0.48 radius 0.3 texture: color 0.97 0.33 0.70 :end :end
Cylinder: start -13.20 -6.80 0 end -13.20 -6.80 1.30 radius 0.2 texture: color 0.35 0.95 0.85 :end :end
Sphere: centre -13.20 -6.00 0.36 radius 0.3 texture: color 0.43 0.87 0.50 :end :end
Cylinder: start -13.20 -5.20 0 end -13.20 -5.20 0.90 radius 0.2 texture: color 0.50 0.80 0.65 :end :end
Sphere: centre -13.20 -4.40 0.54 radius 0.3 texture: color 0.58 0.72 0.80 :end :end
Cylinder: start -13.20 -3.60 0 end -13.20 -3.60 0.50 radius 0.2 texture: color 0.66 0.64 0.45 :end :end
Sphere: centre -13.20 -2.80 0.42 radius 0.3 texture: color 0.73 0.57 0.60 :end :end
Cylinder: start -13.20 -2.00 0 end -13.20 -2.00 1.10 radius 0.2 texture: color 0.81 0.49 0.75 :end :end
Sphere: centre -13.20 -1.20 0.30 radius 0.3 texture: color 0.89 0.41 0.40 :end :end
Cylinder: start -13.20 -0.40 0 end -13.20 -0.40 0.70 radius 0.2 texture: color 0.96 0.34 0.55 :end :end
Sphere: centre -13.20 0.40 0.48 radius 0.3 texture: color 0.34 0.96 0.70 :end :end
Cylinder: start -13.20 1.20 0 end -13.20 1.20 1.30 radius 0.2 texture: color 0.42 0.88 0.85 :end :end
Sphere: centre -13.20 2.00 0.36 radius 0.3 texture: color 0.50 0.80 0.50 :end :end
Cylinder: start -13.20 2.80 0 end -13.20 2.80 0.90 radius 0.2 texture: color 0.57 0.73 0.65 :end :end
Sphere: centre -13.20 3.60 0.54 radius 0.3 texture: color 0.65 0.65 0.80 :end :end
Cylinder: start -13.20 4.40 0 end -13.20 4.40 0.50 radius 0.2 texture: color 0.73 0.57 0.45 :end :end
Sphere: centre -13.20 5.20 0.42 radius 0.3 texture: color 0.80 0.50 0.60 :end :end
Cylinder: start -13.20 6.00 0 end -13.20 6.00 1.10 radius 0.2 texture: color 0.88 0.42 0.75 :end :end
Sphere: centre -13.20 6.80 0.30 radius 0.3 texture: color 0.96 0.34 0.40 :end :end
Cylinder: start -13.20 7.60 0 end -13.20 7.60 0.70 radius 0.2 texture: color 0.33 0.96 0.55 :end :end
Sphere: centre -13.20 8.40 0.48 radius 0.3 texture: color 0.41 0.89 0.70 :end :end
Cylinder: start -13.20 9.20 0 end -13.20 9.20 1.30 radius 0.2 texture: color 0.49 0.81 0.85 :end :end
Sphere: centre -13.20 10.00 0.36 radius 0.3 texture: color 0.57 0.73 0.50 :end :end
Cylinder: start -13.20 10.80 0 end -13.20 10.80 0.90 radius 0.2 texture: color 0.64 0.66 0.65 :end :end
Sphere: centre -13.20 11.60 0.54 radius 0.3 texture: color 0.72 0.58 0.80 :end :end
Cylinder: start -13.20 12.40 0 end -13.20 12.40 0.50 radius 0.2 texture: color 0.80 0.50 0.45 :end :end
Sphere: centre -13.20 13.20 0.42 radius 0.3 texture: color 0.87 0.43 0.60 :end :end
Cylinder: start -13.20 14.00 0 end -13.20 14.00 1.10 radius 0.2 texture: color 0.95 0.35 0.75 :end :end
Sphere: centre -13.20 14.80 0.30 radius 0.3 texture: color 0.33 0.97 0.40 :end :end
Cylinder: start -13.20 15.60 0 end -13.20 15.60 0.70 radius 0.2 texture: color 0.40 0.90 0.55 :end :end
Sphere: centre -13.20 16.40 0.48 radius 0.3 texture: color 0.48 0.82 0.70 :end :end
Cylinder: start -13.20 17.20 0 end -13.20 17.20 1.30 radius 0.2 texture: color 0.56 0.74 0.85 :end :end
Sphere: centre -13.20 18.00 0.36 radius 0.3 texture: color 0.64 0.66 0.50 :end :end
Cylinder: start -13.20 18.80 0 end -13.20 18.80 0.90 radius 0.2 texture: color 0.71 0.59 0.65 :end :end
Sphere: centre -13.20 19.60 0.54 radius 0.3 texture: color 0.79 0.51 0.80 :end :end
Cylinder: start -13.20 20.40 0 end -13.20 20.40 0.50 radius 0.2 texture: color 0.87 0.43 0.45 :end :end
Sphere: centre -13.20 21.20 0.42 radius 0.3 texture: color 0.94 0.36 0.60 :end :end
Cylinder: start -13.20 22.00 0 end -13.20 22.00 1.10 radius 0.2 texture: color 0.32 0.98 0.75 :end :end
Sphere: centre -13.20 22.80 0.30 radius 0.3 texture: color 0.40 0.90 0.40 :end :end
Cylinder: start -13.20 23.60 0 end -13.20 23.60 0.70 radius 0.2 texture: color 0.47 0.82 0.55 :end :end
Sphere: centre -13.20 24.40 0.48 radius 0.3 texture: color 0.55 0.75 0.70 :end :end
Cylinder: start -13.20 25.20 0 end -13.20 25.20 1.30 radius 0.2 texture: color 0.63 0.67 0.85 :end :end
Sphere: centre -13.20 26.00 0.36 radius 0.3 texture: color 0.71 0.59 0.50 :end :end
Cylinder: start -13.20 26.80 0 end -13.20 26.80 0.90 radius 0.2 texture: color 0.78 0.52 0.65 :end :end
Sphere: centre -13.20 27.60 0.54 radius 0.3 texture: color 0.86 0.44 0.80 :end :end
Cylinder: start -13.20 28.40 0 end -13.20 28.40 0.50 radius 0.2 texture: color 0.94 0.36 0.45 :end :end
Sphere: centre -13.20 29.20 0.42 radius 0.3 texture: color 0.31 0.99 0.60 :end :end
Cylinder: start -13.20 30.00 0 end -13.20 30.00 1.10 radius 0.2 texture: color 0.39 0.91 0.75 :end :end
Sphere: centre -13.20 30.80 0.30 radius 0.3 texture: color 0.47 0.83 0.40 :end :end
Cylinder: start -13.20 31.60 0 end -13.20 31.60 0.70 radius 0.2 texture: color 0.54 0.75 0.55 :end :end
Box: corners -12.65 -7.85 0 -12.15 -7.35 0.60 texture: color 0.53 0.77 0.55 :end :end
Cone: start -12.40 -6.80 0 end -12.40 -6.80 1.10 radius start 0.3 end 0 texture: color 0.61 0.69 0.70 :end :end
Box: corners -12.65 -6.25 0 -12.15 -5.75 1.20 texture: color 0.69 0.61 0.85 :end :end
Cone: start -12.40 -5.20 0 end -12.40 -5.20 0.70 radius start 0.3 end 0 texture: color 0.76 0.54 0.50 :end :end
Box: corners -12.65 -4.65 0 -12.15 -4.15 0.80 texture: color 0.84 0.46 0.65 :end :end
Cone: start -12.40 -3.60 0 end -12.40 -3.60 1.30 radius start 0.3 end 0 texture: color 0.92 0.38 0.80 :end :end
Box: corners -12.65 -3.05 0 -12.15 -2.55 0.40 texture: color 0.99 0.31 0.45 :end :end
Cone: start -12.40 -2.00 0 end -12.40 -2.00 0.90 radius start 0.3 end 0 texture: color 0.37 0.93 0.60 :end :end
Box: corners -12.65 -1.45 0 -12.15 -0.95 1.00 texture: color 0.45 0.85 0.75 :end :end
Cone: start -12.40 -0.40 0 end -12.40 -0.40 0.50 radius start 0.3 end 0 texture: color 0.52 0.78 0.40 :end :end
Box: corners -12.65 0.15 0 -12.15 0.65 0.60 texture: color 0.60 0.70 0.55 :end :end
Cone: start -12.40 1.20 0 end -12.40 1.20 1.10 radius start 0.3 end 0 texture: color 0.68 0.62 0.70 :end :end
Box: corners -12.65 1.75 0 -12.15 2.25 1.20 texture: color 0.75 0.54 0.85 :end :end
Cone: start -12.40 2.80 0 end -12.40 2.80 0.70 radius start 0.3 end 0 texture: color 0.83 0.47 0.50 :end :end
Box: corners -12.65 3.35 0 -12.15 3.85 0.80 texture: color 0.91 0.39 0.65 :end :end
Cone: start -12.40 4.40 0 end -12.40 4.40 1.30 radius start 0.3 end 0 texture: color 0.99 0.31 0.80 :end :end
Box: corners -12.65 4.95 0 -12.15 5.45 0.40 texture: color 0.36 0.94 0.45 :end :end
Cone: start -12.40 6.00 0 end -12.40 6.00 0.90 radius start 0.3 end 0 texture: color 0.44 0.86 0.60 :end :end
Box: corners -12.65 6.55 0 -12.15 7.05 1.00 texture: color 0.52 0.78 0.75 :end :end
Cone: start -12.40 7.60 0 end -12.40 7.60 0.50 radius start 0.3 end 0 texture: color 0.59 0.71 0.40 :end :end
Box: corners -12.65 8.15 0 -12.15 8.65 0.60 texture: color 0.67 0.63 0.55 :end :end
Cone: start -12.40 9.20 0 end -12.40 9.20 1.10 radius start 0.3 end 0 texture: color 0.75 0.55 0.70 :end :end
Box: corners -12.65 9.75 0 -12.15 10.25 1.20 texture: color 0.82 0.47 0.85 :end :end
Cone: start -12.40 10.80 0 end -12.40 10.80 0.70 radius start 0.3 end 0 texture: color 0.90 0.40 0.50 :end :end
Box: corners -12.65 11.35 0 -12.15 11.85 0.80 texture: color 0.98 0.32 0.65 :end :end
Cone: start -12.40 12.40 0 end -12.40 12.40 1.30 radius start 0.3 end 0 texture: color 0.36 0.94 0.80 :end :end
Box: corners -12.65 12.95 0 -12.15 13.45 0.40 texture: color 0.43 0.87 0.45 :end :end
Cone: start -12.40 14.00 0 end -12.40 14.00 0.90 radius start 0.3 end 0 texture: color 0.51 0.79 0.60 :end :end
Box: corners -12.65 14.55 0 -12.15 15.05 1.00 texture: color 0.59 0.71 0.75 :end :end
Cone: start -12.40 15.60 0 end -12.40 15.60 0.50 radius start 0.3 end 0 texture: color 0.66 0.64 0.40 :end :end
Box: corners -12.65 16.15 0 -12.15 16.65 0.60 texture: color 0.74 0.56 0.55 :end :end
Cone: start -12.40 17.20 0 end -12.40 17.20 1.10 radius start 0.3 end 0 texture: color 0.82 0.48 0.70 :end :end
Box: corners -12.65 17.75 0 -12.15 18.25 1.20 texture: color 0.90 0.41 0.85 :end :end
Cone: start -12.40 18.80 0 end -12.40 18.80 0.70 radius start 0.3 end 0 texture: color 0.97 0.33 0.50 :end :end
Box: corners -12.65 19.35 0 -12.15 19.85 0.80 texture: color 0.35 0.95 0.65 :end :end
Cone: start -12.40 20.40 0 end -12.40 20.40 1.30 radius start 0.3 end 0 texture: color 0.43 0.87 0.80 :end :end
Box: corners -12.65 20.95 0 -12.15 21.45 0.40 texture: color 0.50 0.80 0.45 :end :end
Cone: start -12.40 22.00 0 end -12.40 22.00 0.90 radius start 0.3 end 0 texture: color 0.58 0.72 0.60 :end :end
Box: corners -12.65 22.55 0 -12.15 23.05 1.00 texture: color 0.66 0.64 0.75 :end :end
Cone: start -12.40 23.60 0 end -12.40 23.60 0.50 radius start 0.3 end 0 texture: color 0.73 0.57 0.40 :end :end
Box: corners -12.65 24.15 0 -12.15 24.65 0.60 texture: color 0.81 0.49 0.55 :end :end
Cone: start -12.40 25.20 0 end -12.40 25.20 1.10 radius start 0.3 end 0 texture: color 0.89 0.41 0.70 :end :end
Box: corners -12.65 25.75 0 -12.15 26.25 1.20 texture: color 0.96 0.34 0.85 :end :end
Cone: start -12.40 26.80 0 end -12.40 26.80 0.70 radius start 0.3 end 0 texture: color 0.34 0.96 0.50 :end :end
Box: corners -12.65 27.35 0 -12.15 27.85 0.80 texture: color 0.42 0.88 0.65 :end :end
Cone: start -12.40 28.40 0 end -12.40 28.40 1.30 radius start 0.3 end 0 texture: color 0.50 0.80 0.80 :end :end
Box: corners -12.65 28.95 0 -12.15 29.45 0.40 texture: color 0.57 0.73 0.45 :end :end
Cone: start -12.40 30.00 0 end -12.40 30.00 0.90 radius start 0.3 end 0 texture: color 0.65 0.65 0.60 :end :end
Box: corners -12.65 30.55 0 -12.15 31.05 1.00 texture: color 0.73 0.57 0.75 :end :end
Cone: start -12.40 31.60 0 end -12.40 31.60 0.50 radius start 0.3 end 0 texture: color 0.80 0.50 0.40 :end :end
Cylinder: start -11.60 -7.60 0 end -11.60 -7.60 0.40 radius 0.2 texture: color 0.79 0.51 0.40 :end :end
Sphere: centre -11.60 -6.80 0.39 radius 0.3 texture: color 0.87 0.43 0.55 :end :end
Cylinder: start -11.60 -6.00 0 end -11.60 -6.00 1.00 radius 0.2 texture: color 0.94 0.36 0.70 :end :end
Sphere: centre -11.60 -5.20 0.57 radius 0.3 texture: color 0.32 0.98 0.85 :end :end
Cylinder: start -11.60 -4.40 0 end -11.60 -4.40 0.60 radius 0.2 texture: color 0.40 0.90 0.50 :end :end
Sphere: centre -11.60 -3.60 0.45 radius 0.3 texture: color 0.47 0.82 0.65 :end :end
Cylinder: start -11.60 -2.80 0 end -11.60 -2.80 1.20 radius 0.2 texture: color 0.55 0.75 0.80 :end :end
Sphere: centre -11.60 -2.00 0.33 radius 0.3 texture: color 0.63 0.67 0.45 :end :end
Cylinder: start -11.60 -1.20 0 end -11.60 -1.20 0.80 radius 0.2 texture: color 0.71 0.59 0.60 :end :end
Sphere: centre -11.60 -0.40 0.51 radius 0.3 texture: color 0.78 0.52 0.75 :end :end
Cylinder: start -11.60 0.40 0 end -11.60 0.40 0.40 radius 0.2 texture: color 0.86 0.44 0.40 :end :end
Sphere: centre -11.60 1.20 0.39 radius 0.3 texture: color 0.94 0.36 0.55 :end :end
Cylinder: start -11.60 2.00 0 end -11.60 2.00 1.00 radius 0.2 texture: color 0.31 0.99 0.70 :end :end
Sphere: centre -11.60 2.80 0.57 radius 0.3 texture: color 0.39 0.91 0.85 :end :end
Cylinder: start -11.60 3.60 0 end -11.60 3.60 0.60 radius 0.2 texture: color 0.47 0.83 0.50 :end :end
Sphere: centre -11.60 4.40 0.45 radius 0.3 texture: color 0.54 0.75 0.65 :end :end
Cylinder: start -11.60 5.20 0 end -11.60 5.20 1.20 radius 0.2 texture: color 0.62 0.68 0.80 :end :end
Sphere: centre -11.60 6.00 0.33 radius 0.3 texture: color 0.70 0.60 0.45 :end :end
Cylinder: start -11.60 6.80 0 end -11.60 6.80 0.80 radius 0.2 texture: color 0.78 0.52 0.60 :end :end
Sphere: centre -11.60 7.60 0.51 radius 0.3 texture: color 0.85 0.45 0.75 :end :end
Cylinder: start -11.60 8.40 0 end -11.60 8.40 0.40 radius 0.2 texture: color 0.93 0.37 0.40 :end :end
Sphere: centre -11.60 9.20 0.39 radius 0.3 texture: color 0.31 0.99 0.55 :end :end
Cylinder: start -11.60 10.00 0 end -11.60 10.00 1.00 radius 0.2 texture: color 0.38 0.92 0.70 :end :end
Sphere: centre -11.60 10.80 0.57 radius 0.3 texture: color 0.46 0.84 0.85 :end :end
Cylinder: start -11.60 11.60 0 end -11.60 11.60 0.60 radius 0.2 texture: color 0.54 0.76 0.50 :end :end
Sphere: centre -11.60 12.40 0.45 radius 0.3 texture: color 0.61 0.69 0.65 :end :end
Cylinder: start -11.60 13.20 0 end -11.60 13.20 1.20 radius 0.2 texture: color 0.69 0.61 0.80 :end :end
Sphere: centre -11.60 14.00 0.33 radius 0.3 texture: color 0.77 0.53 0.45 :end :end
Cylinder: start -11.60 14.80 0 end -11.60 14.80 0.80 radius 0.2 texture: color 0.85 0.45 0.60 :end :end
Sphere: centre -11.60 15.60 0.51 radius 0.3 texture: color 0.92 0.38 0.75 :end :end
Cylinder: start -11.60 16.40 0 end -11.60 16.40 0.40 radius 0.2 texture: color 0.30 1.00 0.40 :end :end
Sphere: centre -11.60 17.20 0.39 radius 0.3 texture: color 0.38 0.92 0.55 :end :end
Cylinder: start -11.60 18.00 0 end -11.60 18.00 1.00 radius 0.2 texture: color 0.45 0.85 0.70 :end :end
Sphere: centre -11.60 18.80 0.57 radius 0.3 texture: color 0.53 0.77 0.85 :end :end
Cylinder: start -11.60 19.60 0 end -11.60 19.60 0.60 radius 0.2 texture: color 0.61 0.69 0.50 :end :end
Sphere: centre -11.60 20.40 0.45 radius 0.3 texture: color 0.69 0.61 0.65 :end :end
Cylinder: start -11.60 21.20 0 end -11.60 21.20 1.20 radius 0.2 texture: color 0.76 0.54 0.80 :end :end
Sphere: centre -11.60 22.00 0.33 radius 0.3 texture: color 0.84 0.46 0.45 :end :end
Cylinder: start -11.60 22.80 0 end -11.60 22.80 0.80 radius 0.2 texture: color 0.92 0.38 0.60 :end :end
Sphere: centre -11.60 23.60 0.51 radius 0.3 texture: color 0.99 0.31 0.75 :end :end
Cylinder: start -11.60 24.40 0 end -11.60 24.40 0.40 radius 0.2 texture: color 0.37 0.93 0.40 :end :end
Sphere: centre -11.60 25.20 0.39 radius 0.3 texture: color 0.45 0.85 0.55 :end :end
Cylinder: start -11.60 26.00 0 end -11.60 26.00 1.00 radius 0.2 texture: color 0.52 0.78 0.70 :end :end
Sphere: centre -11.60 26.80 0.57 radius 0.3 texture: color 0.60 0.70 0.85 :end :end
Cylinder: start -11.60 27.60 0 end -11.60 27.60 0.60 radius 0.2 texture: color 0.68 0.62 0.50 :end :end
Sphere: centre -11.60 28.40 0.45 radius 0.3 texture: color 0.75 0.54 0.65 :end :end
Cylinder: start -11.60 29.20 0 end -11.60 29.20 1.20 radius 0.2 texture: color 0.83 0.47 0.80 :end :end
Sphere: centre -11.60 30.00 0.33 radius 0.3 texture: color 0.91 0.39 0.45 :end :end
Cylinder: start -11.60 30.80 0 end -11.60 30.80 0.80 radius 0.2 texture: color 0.99 0.31 0.60 :end :end
Sphere: centre -11.60 31.60 0.51 radius 0.3 texture: color 0.36 0.94 0.75 :end :end
Cone: start -10.80 -7.60 0 end -10.80 -7.60 1.20 radius start 0.3 end 0 texture: color 0.35 0.95 0.75 :end :end
Box: corners -11.05 -7.05 0 -10.55 -6.55 0.30 texture: color 0.43 0.87 0.40 :end :end
Cone: start -10.80 -6.00 0 end -10.80 -6.00 0.80 radius start 0.3 end 0 texture: color 0.50 0.80 0.55 :end :end
Box: corners -11.05 -5.45 0 -10.55 -4.95 0.90 texture: color 0.58 0.72 0.70 :end :end
Cone: start -10.80 -4.40 0 end -10.80 -4.40 1.40 radius start 0.3 end 0 texture: color 0.66 0.64 0.85 :end :end
Box: corners -11.05 -3.85 0 -10.55 -3.35 0.50 texture: color 0.73 0.57 0.50 :end :end
Cone: start -10.80 -2.80 0 end -10.80 -2.80 1.00 radius start 0.3 end 0 texture: color 0.81 0.49 0.65 :end :end
Box: corners -11.05 -2.25 0 -10.55 -1.75 1.10 texture: color 0.89 0.41 0.80 :end :end
Cone: start -10.80 -1.20 0 end -10.80 -1.20 0.60 radius start 0.3 end 0 texture: color 0.96 0.34 0.45 :end :end
Box: corners -11.05 -0.65 0 -10.55 -0.15 0.70 texture: color 0.34 0.96 0.60 :end :end
Cone: start -10.80 0.40 0 end -10.80 0.40 1.20 radius start 0.3 end 0 texture: color 0.42 0.88 0.75 :end :end
Box: corners -11.05 0.95 0 -10.55 1.45 0.30 texture: color 0.50 0.80 0.40 :end :end
Cone: start -10.80 2.00 0 end -10.80 2.00 0.80 radius start 0.3 end 0 texture: color 0.57 0.73 0.55 :end :end
Box: corners -11.05 2.55 0 -10.55 3.05 0.90 texture: color 0.65 0.65 0.70 :end :end
Cone: start -10.80 3.60 0 end -10.80 3.60 1.40 radius start 0.3 end 0 texture: color 0.73 0.57 0.85 :end :end
Box: corners -11.05 4.15 0 -10.55 4.65 0.50 texture: color 0.80 0.50 0.50 :end :end
Cone: start -10.80 5.20 0 end -10.80 5.20 1.00 radius start 0.3 end 0 texture: color 0.88 0.42 0.65 :end :end
Box: corners -11.05 5.75 0 -10.55 6.25 1.10 texture: color 0.96 0.34 0.80 :end :end
Cone: start -10.80 6.80 0 end -10.80 6.80 0.60 radius start 0.3 end 0 texture: color 0.33 0.96 0.45 :end :end
Box: corners -11.05 7.35 0 -10.55 7.85 0.70 texture: color 0.41 0.89 0.60 :end :end
Cone: start -10.80 8.40 0 end -10.80 8.40 1.20 radius start 0.3 end 0 texture: color 0.49 0.81 0.75 :end :end
Box: corners -11.05 8.95 0 -10.55 9.45 0.30 texture: color 0.57 0.73 0.40 :end :end
Cone: start -10.80 10.00 0 end -10.80 10.00 0.80 radius start 0.3 end 0 texture: color 0.64 0.66 0.55 :end :end
Box: corners -11.05 10.55 0 -10.55 11.05 0.90 texture: color 0.72 0.58 0.70 :end :end
Cone: start -10.80 11.60 0 end -10.80 11.60 1.40 radius start 0.3 end 0 texture: color 0.80 0.50 0.85 :end :end
Box: corners -11.05 12.15 0 -10.55 12.65 0.50 texture: color 0.87 0.43 0.50 :end :end
Cone: start -10.80 13.20 0 end -10.80 13.20 1.00 radius start 0.3 end 0 texture: color 0.95 0.35 0.65 :end :end
Box: corners -11.05 13.75 0 -10.55 14.25 1.10 texture: color 0.33 0.97 0.80 :end :end
Cone: start -10.80 14.80 0 end -10.80 14.80 0.60 radius start 0.3 end 0 texture: color 0.40 0.90 0.45 :end :end
Box: corners -11.05 15.35 0 -10.55 15.85 0.70 texture: color 0.48 0.82 0.60 :end :end
Cone: start -10.80 16.40 0 end -10.80 16.40 1.20 radius start 0.3 end 0 texture: color 0.56 0.74 0.75 :end :end
Box: corners -11.05 16.95 0 -10.55 17.45 0.30 texture: color 0.64 0.66 0.40 :end :end
Cone: start -10.80 18.00 0 end -10.80 18.00 0.80 radius start 0.3 end 0 texture: color 0.71 0.59 0.55 :end :end
Box: corners -11.05 18.55 0 -10.55 19.05 0.90 texture: color 0.79 0.51 0.70 :end :end
Cone: start -10.80 19.60 0 end -10.80 19.60 1.40 radius start 0.3 end 0 texture: color 0.87 0.43 0.85 :end :end
Box: corners -11.05 20.15 0 -10.55 20.65 0.50 texture: color 0.94 0.36 0.50 :end :end
Cone: start -10.80 21.20 0 end -10.80 21.20 1.00 radius start 0.3 end 0 texture: color 0.32 0.98 0.65 :end :end
Box: corners -11.05 21.75 0 -10.55 22.25 1.10 texture: color 0.40 0.90 0.80 :end :end
Cone: start -10.80 22.80 0 end -10.80 22.80 0.60 radius start 0.3 end 0 texture: color 0.47 0.82 0.45 :end :end
Box: corners -11.05 23.35 0 -10.55 23.85 0.70 texture: color 0.55 0.75 0.60 :end :end
Cone: start -10.80 24.40 0 end -10.80 24.40 1.20 radius start 0.3 end 0 texture: color 0.63 0.67 0.75 :end :end
Box: corners -11.05 24.95 0 -10.55 25.45 0.30 texture: color 0.71 0.59 0.40 :end :end
Cone: start -10.80 26.00 0 end -10.80 26.00 0.80 radius start 0.3 end 0 texture: color 0.78 0.52 0.55 :end :end
Box: corners -11.05 26.55 0 -10.55 27.05 0.90 texture: color 0.86 0.44 0.70 :end :end
Cone: start -10.80 27.60 0 end -10.80 27.60 1.40 radius start 0.3 end 0 texture: color 0.94 0.36 0.85 :end :end
Box: corners -11.05 28.15 0 -10.55 28.65 0.50 texture: color 0.31 0.99 0.50 :end :end
Cone: start -10.80 29.20 0 end -10.80 29.20 1.00 radius start 0.3 end 0 texture: color 0.39 0.91 0.65 :end :end
Box: corners -11.05 29.75 0 -10.55 30.25 1.10 texture: color 0.47 0.83 0.80 :end :end
Cone: start -10.80 30.80 0 end -10.80 30.80 0.60 radius start 0.3 end 0 texture: color 0.54 0.75 0.45 :end :end
Box: corners -11.05 31.35 0 -10.55 31.85 0.70 texture: color 0.62 0.68 0.60 :end :end
Sphere: centre -10.00 -7.60 0.42 radius 0.3 texture: color 0.61 0.69 0.60 :end :end
Cylinder: start -10.00 -6.80 0 end -10.00 -6.80 1.10 radius 0.2 texture: color 0.69 0.61 0.75 :end :end
Sphere: centre -10.00 -6.00 0.30 radius 0.3 texture: color 0.76 0.54 0.40 :end :end
Cylinder: start -10.00 -5.20 0 end -10.00 -5.20 0.70 radius 0.2 texture: color 0.84 0.46 0.55 :end :end
Sphere: centre -10.00 -4.40 0.48 radius 0.3 texture: color 0.92 0.38 0.70 :end :end
Cylinder: start -10.00 -3.60 0 end -10.00 -3.60 1.30 radius 0.2 texture: color 0.99 0.31 0.85 :end :end
Sphere: centre -10.00 -2.80 0.36 radius 0.3 texture: color 0.37 0.93 0.50 :end :end
Cylinder: start -10.00 -2.00 0 end -10.00 -2.00 0.90 radius 0.2 texture: color 0.45 0.85 0.65 :end :end
Sphere: centre -10.00 -1.20 0.54 radius 0.3 texture: color 0.52 0.78 0.80 :end :end
Cylinder: start -10.00 -0.40 0 end -10.00 -0.40 0.50 radius 0.2 texture: color 0.60 0.70 0.45 :end :end
Sphere: centre -10.00 0.40 0.42 radius 0.3 texture: color 0.68 0.62 0.60 :end :end
Cylinder: start -10.00 1.20 0 end -10.00 1.20 1.10 radius 0.2 texture: color 0.75 0.54 0.75 :end :end
Sphere: centre -10.00 2.00 0.30 radius 0.3 texture: color 0.83 0.47 0.40 :end :end
Cylinder: start -10.00 2.80 0 end -10.00 2.80 0.70 radius 0.2 texture: color 0.91 0.39 0.55 :end :end
Sphere: centre -10.00 3.60 0.48 radius 0.3 texture: color 0.99 0.31 0.70 :end :end
Cylinder: start -10.00 4.40 0 end -10.00 4.40 1.30 radius 0.2 texture: color 0.36 0.94 0.85 :end :end
Sphere: centre -10.00 5.20 0.36 radius 0.3 texture: color 0.44 0.86 0.50 :end :end
Cylinder: start -10.00 6.00 0 end -10.00 6.00 0.90 radius 0.2 texture: color 0.52 0.78 0.65 :end :end
Sphere: centre -10.00 6.80 0.54 radius 0.3 texture: color 0.59 0.71 0.80 :end :end
Cylinder: start -10.00 7.60 0 end -10.00 7.60 0.50 radius 0.2 texture: color 0.67 0.63 0.45 :end :end
Sphere: centre -10.00 8.40 0.42 radius 0.3 texture: color 0.75 0.55 0.60 :end :end
Cylinder: start -10.00 9.20 0 end -10.00 9.20 1.10 radius 0.2 texture: color 0.82 0.47 0.75 :end :end
Sphere: centre -10.00 10.00 0.30 radius 0.3 texture: color 0.90 0.40 0.40 :end :end
Cylinder: start -10.00 10.80 0 end -10.00 10.80 0.70 radius 0.2 texture: color 0.98 0.32 0.55 :end :end
Sphere: centre -10.00 11.60 0.48 radius 0.3 texture: color 0.36 0.94 0.70 :end :end
Cylinder: start -10.00 12.40 0 end -10.00 12.40 1.30 radius 0.2 texture: color 0.43 0.87 0.85 :end :end
Sphere: centre -10.00 13.20 0.36 radius 0.3 texture: color 0.51 0.79 0.50 :end :end
Cylinder: start -10.00 14.00 0 end -10.00 14.00 0.90 radius 0.2 texture: color 0.59 0.71 0.65 :end :end
Sphere: centre -10.00 14.80 0.54 radius 0.3 texture: color 0.66 0.64 0.80 :end :end
Cylinder: start -10.00 15.60 0 end -10.00 15.60 0.50 radius 0.2 texture: color 0.74 0.56 0.45 :end :end
Sphere: centre -10.00 16.40 0.42 radius 0.3 texture: color 0.82 0.48 0.60 :end :end
Cylinder: start -10.00 17.20 0 end -10.00 17.20 1.10 radius 0.2 texture: color 0.90 0.41 0.75 :end :end
Sphere: centre -10.00 18.00 0.30 radius 0.3 texture: color 0.97 0.33 0.40 :end :end
Cylinder: start -10.00 18.80 0 end -10.00 18.80 0.70 radius 0.2 texture: color 0.35 0.95 0.55 :end :end
Sphere: centre -10.00 19.60 0.48 radius 0.3 texture: color 0.43 0.87 0.70 :end :end
Cylinder: start -10.00 20.40 0 end -10.00 20.40 1.30 radius 0.2 texture: color 0.50 0.80 0.85 :end :end
Sphere: centre -10.00 21.20 0.36 radius 0.3 texture: color 0.58 0.72 0.50 :end :end
Cylinder: start -10.00 22.00 0 end -10.00 22.00 0.90 radius 0.2 texture: color 0.66 0.64 0.65 :end :end
Sphere: centre -10.00 22.80 0.54 radius 0.3 texture: color 0.73 0.57 0.80 :end :end
Cylinder: start -10.00 23.60 0 end -10.00 23.60 0.50 radius 0.2 texture: color 0.81 0.49 0.45 :end :end
Sphere: centre -10.00 24.40 0.42 radius 0.3 texture: color 0.89 0.41 0.60 :end :end
Cylinder: start -10.00 25.20 0 end -10.00 25.20 1.10 radius 0.2 texture: color 0.96 0.34 0.75 :end :end
Sphere: centre -10.00 26.00 0.30 radius 0.3 texture: color 0.34 0.96 0.40 :end :end
Cylinder: start -10.00 26.80 0 end -10.00 26.80 0.70 radius 0.2 texture: color 0.42 0.88 0.55 :end :end
Sphere: centre -10.00 27.60 0.48 radius 0.3 texture: color 0.50 0.80 0.70 :end :end
Cylinder: start -10.00 28.40 0 end -10.00 28.40 1.30 radius 0.2 texture: color 0.57 0.73 0.85 :end :end
Sphere: centre -10.00 29.20 0.36 radius 0.3 texture: color 0.65 0.65 0.50 :end :end
Cylinder: start -10.00 30.00 0 end -10.00 30.00 0.90 radius 0.2 texture: color 0.73 0.57 0.65 :end :end
Sphere: centre -10.00 30.80 0.54 radius 0.3 texture: color 0.80 0.50 0.80 :end :end
Cylinder: start -10.00 31.60 0 end -10.00 31.60 0.50 radius 0.2 texture: color 0.88 0.42 0.45 :end :end
Box: corners -9.45 -7.85 0 -8.95 -7.35 0.40 texture: color 0.87 0.43 0.45 :end :end
Cone: start -9.20 -6.80 0 end -9.20 -6.80 0.90 radius start 0.3 end 0 texture: color 0.94 0.36 0.60 :end :end
Box: corners -9.45 -6.25 0 -8.95 -5.75 1.00 texture: color 0.32 0.98 0.75 :end :end
Cone: start -9.20 -5.20 0 end -9.20 -5.20 0.50 radius start 0.3 end 0 texture: color 0.40 0.90 0.40 :end :end
Box: corners -9.45 -4.65 0 -8.95 -4.15 0.60 texture: color 0.47 0.82 0.55 :end :end
Cone: start -9.20 -3.60 0 end -9.20 -3.60 1.10 radius start 0.3 end 0 texture: color 0.55 0.75 0.70 :end :end
Box: corners -9.45 -3.05 0 -8.95 -2.55 1.20 texture: color 0.63 0.67 0.85 :end :end
Cone: start -9.20 -2.00 0 end -9.20 -2.00 0.70 radius start 0.3 end 0 texture: color 0.71 0.59 0.50 :end :end
Box: corners -9.45 -1.45 0 -8.95 -0.95 0.80 texture: color 0.78 0.52 0.65 :end :end
Cone: start -9.20 -0.40 0 end -9.20 -0.40 1.30 radius start 0.3 end 0 texture: color 0.86 0.44 0.80 :end :end
Box: corners -9.45 0.15 0 -8.95 0.65 0.40 texture: color 0.94 0.36 0.45 :end :end
Cone: start -9.20 1.20 0 end -9.20 1.20 0.90 radius start 0.3 end 0 texture: color 0.31 0.99 0.60 :end :end
Box: corners -9.45 1.75 0 -8.95 2.25 1.00 texture: color 0.39 0.91 0.75 :end :end
Cone: start -9.20 2.80 0 end -9.20 2.80 0.50 radius start 0.3 end 0 texture: color 0.47 0.83 0.40 :end :end
Box: corners -9.45 3.35 0 -8.95 3.85 0.60 texture: color 0.54 0.75 0.55 :end :end
Cone: start -9.20 4.40 0 end -9.20 4.40 1.10 radius start 0.3 end 0 texture: color 0.62 0.68 0.70 :end :end
Box: corners -9.45 4.95 0 -8.95 5.45 1.20 texture: color 0.70 0.60 0.85 :end :end
Cone: start -9.20 6.00 0 end -9.20 6.00 0.70 radius start 0.3 end 0 texture: color 0.78 0.52 0.50 :end :end
Box: corners -9.45 6.55 0 -8.95 7.05 0.80 texture: color 0.85 0.45 0.65 :end :end
Cone: start -9.20 7.60 0 end -9.20 7.60 1.30 radius start 0.3 end 0 texture: color 0.93 0.37 0.80 :end :end
Box: corners -9.45 8.15 0 -8.95 8.65 0.40 texture: color 0.31 0.99 0.45 :end :end
Cone: start -9.20 9.20 0 end -9.20 9.20 0.90 radius start 0.3 end 0 texture: color 0.38 0.92 0.60 :end :end
Box: corners -9.45 9.75 0 -8.95 10.25 1.00 texture: color 0.46 0.84 0.75 :end :end
Cone: start -9.20 10.80 0 end -9.20 10.80 0.50 radius start 0.3 end 0 texture: color 0.54 0.76 0.40 :end :end
Box: corners -9.45 11.35 0 -8.95 11.85 0.60 texture: color 0.61 0.69 0.55 :end :end
Cone: start -9.20 12.40 0 end -9.20 12.40 1.10 radius start 0.3 end 0 texture: color 0.69 0.61 0.70 :end :end
Box: corners -9.45 12.95 0 -8.95 13.45 1.20 texture: color 0.77 0.53 0.85 :end :end
Cone: start -9.20 14.00 0 end -9.20 14.00 0.70 radius start 0.3 end 0 texture: color 0.85 0.45 0.50 :end :end
Box: corners -9.45 14.55 0 -8.95 15.05 0.80 texture: color 0.92 0.38 0.65 :end :end
Cone: start -9.20 15.60 0 end -9.20 15.60 1.30 radius start 0.3 end 0 texture: color 0.30 1.00 0.80 :end :end
Box: corners -9.45 16.15 0 -8.95 16.65 0.40 texture: color 0.38 0.92 0.45 :end :end
Cone: start -9.20 17.20 0 end -9.20 17.20 0.90 radius start 0.3 end 0 texture: color 0.45 0.85 0.60 :end :end
Box: corners -9.45 17.75 0 -8.95 18.25 1.00 texture: color 0.53 0.77 0.75 :end :end
Cone: start -9.20 18.80 0 end -9.20 18.80 0.50 radius start 0.3 end 0 texture: color 0.61 0.69 0.40 :end :end
Box: corners -9.45 19.35 0 -8.95 19.85 0.60 texture: color 0.69 0.61 0.55 :end :end
Cone: start -9.20 20.40 0 end -9.20 20.40 1.10 radius start 0.3 end 0 texture: color 0.76 0.54 0.70 :end :end
Box: corners -9.45 20.95 0 -8.95 21.45 1.20 texture: color 0.84 0.46 0.85 :end :end
Cone: start -9.20 22.00 0 end -9.20 22.00 0.70 radius start 0.3 end 0 texture: color 0.92 0.38 0.50 :end :end
Box: corners -9.45 22.55 0 -8.95 23.05 0.80 texture: color 0.99 0.31 0.65 :end :end
Cone: start -9.20 23.60 0 end -9.20 23.60 1.30 radius start 0.3 end 0 texture: color 0.37 0.93 0.80 :end :end
Box: corners -9.45 24.15 0 -8.95 24.65 0.40 texture: color 0.45 0.85 0.45 :end :end
Cone: start -9.20 25.20 0 end -9.20 25.20 0.90 radius start 0.3 end 0 texture: color 0.52 0.78 0.60 :end :end
Box: corners -9.45 25.75 0 -8.95 26.25 1.00 texture: color 0.60 0.70 0.75 :end :end
Cone: start -9.20 26.80 0 end -9.20 26.80 0.50 radius start 0.3 end 0 texture: color 0.68 0.62 0.40 :end :end
Box: corners -9.45 27.35 0 -8.95 27.85 0.60 texture: color 0.75 0.54 0.55 :end :end
Cone: start -9.20 28.40 0 end -9.20 28.40 1.10 radius start 0.3 end 0 texture: color 0.83 0.47 0.70 :end :end
Box: corners -9.45 28.95 0 -8.95 29.45 1.20 texture: color 0.91 0.39 0.85 :end :end
Cone: start -9.20 30.00 0 end -9.20 30.00 0.70 radius start 0.3 end 0 texture: color 0.99 0.31 0.50 :end :end
Box: corners -9.45 30.55 0 -8.95 31.05 0.80 texture: color 0.36 0.94 0.65 :end :end
Cone: start -9.20 31.60 0 end -9.20 31.60 1.30 radius start 0.3 end 0 texture: color 0.44 0.86 0.80 :end :end
Cylinder: start -8.40 -7.60 0 end -8.40 -7.60 1.20 radius 0.2 texture: color 0.43 0.87 0.80 :end :end
Sphere: centre -8.40 -6.80 0.33 radius 0.3 texture: color 0.50 0.80 0.45 :end :end
Cylinder: start -8.40 -6.00 0 end -8.40 -6.00 0.80 radius 0.2 texture: color 0.58 0.72 0.60 :end :end
Sphere: centre -8.40 -5.20 0.51 radius 0.3 texture: color 0.66 0.64 0.75 :end :end
Cylinder: start -8.40 -4.40 0 end -8.40 -4.40 0.40 radius 0.2 texture: color 0.73 0.57 0.40 :end :end
Sphere: centre -8.40 -3.60 0.39 radius 0.3 texture: color 0.81 0.49 0.55 :end :end
Cylinder: start -8.40 -2.80 0 end -8.40 -2.80 1.00 radius 0.2 texture: color 0.89 0.41 0.70 :end :end
Sphere: centre -8.40 -2.00 0.57 radius 0.3 texture: color 0.96 0.34 0.85 :end :end
Cylinder: start -8.40 -1.20 0 end -8.40 -1.20 0.60 radius 0.2 texture: color 0.34 0.96 0.50 :end :end
Sphere: centre -8.40 -0.40 0.45 radius 0.3 texture: color 0.42 0.88 0.65 :end :end
Cylinder: start -8.40 0.40 0 end -8.40 0.40 1.20 radius 0.2 texture: color 0.50 0.80 0.80 :end :end
Sphere: centre -8.40 1.20 0.33 radius 0.3 texture: color 0.57 0.73 0.45 :end :end
Cylinder: start -8.40 2.00 0 end -8.40 2.00 0.80 radius 0.2 texture: color 0.65 0.65 0.60 :end :end
Sphere: centre -8.40 2.80 0.51 radius 0.3 texture: color 0.73 0.57 0.75 :end :end
Cylinder: start -8.40 3.60 0 end -8.40 3.60 0.40 radius 0.2 texture: color 0.80 0.50 0.40 :end :end
Sphere: centre -8.40 4.40 0.39 radius 0.3 texture: color 0.88 0.42 0.55 :end :end
Cylinder: start -8.40 5.20 0 end -8.40 5.20 1.00 radius 0.2 texture: color 0.96 0.34 0.70 :end :end
Sphere: centre -8.40 6.00 0.57 radius 0.3 texture: color 0.33 0.96 0.85 :end :end
Cylinder: start -8.40 6.80 0 end -8.40 6.80 0.60 radius 0.2 texture: color 0.41 0.89 0.50 :end :end
Sphere: centre -8.40 7.60 0.45 radius 0.3 texture: color 0.49 0.81 0.65 :end :end
Cylinder: start -8.40 8.40 0 end -8.40 8.40 1.20 radius 0.2 texture: color 0.57 0.73 0.80 :end :end
Sphere: centre -8.40 9.20 0.33 radius 0.3 texture: color 0.64 0.66 0.45 :end :end
Cylinder: start -8.40 10.00 0 end -8.40 10.00 0.80 radius 0.2 texture: color 0.72 0.58 0.60 :end :end
Sphere: centre -8.40 10.80 0.51 radius 0.3 texture: color 0.80 0.50 0.75 :end :end
Cylinder: start -8.40 11.60 0 end -8.40 11.60 0.40 radius 0.2 texture: color 0.87 0.43 0.40 :end :end
Sphere: centre -8.40 12.40 0.39 radius 0.3 texture: color 0.95 0.35 0.55 :end :end
Cylinder: start -8.40 13.20 0 end -8.40 13.20 1.00 radius 0.2 texture: color 0.33 0.97 0.70 :end :end
Sphere: centre -8.40 14.00 0.57 radius 0.3 texture: color 0.40 0.90 0.85 :end :end
Cylinder: start -8.40 14.80 0 end -8.40 14.80 0.60 radius 0.2 texture: color 0.48 0.82 0.50 :end :end
Sphere: centre -8.40 15.60 0.45 radius 0.3 texture: color 0.56 0.74 0.65 :end :end
Cylinder: start -8.40 16.40 0 end -8.40 16.40 1.20 radius 0.2 texture: color 0.64 0.66 0.80 :end :end
Sphere: centre -8.40 17.20 0.33 radius 0.3 texture: color 0.71 0.59 0.45 :end :end
Cylinder: start -8.40 18.00 0 end -8.40 18.00 0.80 radius 0.2 texture: color 0.79 0.51 0.60 :end :end
Sphere: centre -8.40 18.80 0.51 radius 0.3 texture: color 0.87 0.43 0.75 :end :end
Cylinder: start -8.40 19.60 0 end -8.40 19.60 0.40 radius 0.2 texture: color 0.94 0.36 0.40 :end :end
Sphere: centre -8.40 20.40 0.39 radius 0.3 texture: color 0.32 0.98 0.55 :end :end
Cylinder: start -8.40 21.20 0 end -8.40 21.20 1.00 radius 0.2 texture: color 0.40 0.90 0.70 :end :end
Sphere: centre -8.40 22.00 0.57 radius 0.3 texture: color 0.47 0.82 0.85 :end :end
Cylinder: start -8.40 22.80 0 end -8.40 22.80 0.60 radius 0.2 texture: color 0.55 0.75 0.50 :end :end
Sphere: centre -8.40 23.60 0.45 radius 0.3 texture: color 0.63 0.67 0.65 :end :end
Cylinder: start -8.40 24.40 0 end -8.40 24.40 1.20 radius 0.2 texture: color 0.71 0.59 0.80 :end :end
Sphere: centre -8.40 25.20 0.33 radius 0.3 texture: color 0.78 0.52 0.45 :end :end
Cylinder: start -8.40 26.00 0 end -8.40 26.00 0.80 radius 0.2 texture: color 0.86 0.44 0.60 :end :end
Sphere: centre -8.40 26.80 0.51 radius 0.3 texture: color 0.94 0.36 0.75 :end :end
Cylinder: start -8.40 27.60 0 end -8.40 27.60 0.40 radius 0.2 texture: color 0.31 0.99 0.40 :end :end
Sphere: centre -8.40 28.40 0.39 radius 0.3 texture: color 0.39 0.91 0.55 :end :end
Cylinder: start -8.40 29.20 0 end -8.40 29.20 1.00 radius 0.2 texture: color 0.47 0.83 0.70 :end :end
Sphere: centre -8.40 30.00 0.57 radius 0.3 texture: color 0.54 0.75 0.85 :end :end
Cylinder: start -8.40 30.80 0 end -8.40 30.80 0.60 radius 0.2 texture: color 0.62 0.68 0.50 :end :end
Sphere: centre -8.40 31.60 0.45 radius 0.3 texture: color 0.70 0.60 0.65 :end :end
Cone: start -7.60 -7.60 0 end -7.60 -7.60 1.00 radius start 0.3 end 0 texture: color 0.69 0.61 0.65 :end :end
Box: corners -7.85 -7.05 0 -7.35 -6.55 1.10 texture: color 0.76 0.54 0.80 :end :end
Cone: start -7.60 -6.00 0 end -7.60 -6.00 0.60 radius start 0.3 end 0 texture: color 0.84 0.46 0.45 :end :end
Box: corners -7.85 -5.45 0 -7.35 -4.95 0.70 texture: color 0.92 0.38 0.60 :end :end
Cone: start -7.60 -4.40 0 end -7.60 -4.40 1.20 radius start 0.3 end 0 texture: color 0.99 0.31 0.75 :end :end
Box: corners -7.85 -3.85 0 -7.35 -3.35 0.30 texture: color 0.37 0.93 0.40 :end :end
Cone: start -7.60 -2.80 0 end -7.60 -2.80 0.80 radius start 0.3 end 0 texture: color 0.45 0.85 0.55 :end :end
Box: corners -7.85 -2.25 0 -7.35 -1.75 0.90 texture: color 0.52 0.78 0.70 :end :end
Cone: start -7.60 -1.20 0 end -7.60 -1.20 1.40 radius start 0.3 end 0 texture: color 0.60 0.70 0.85 :end :end
Box: corners -7.85 -0.65 0 -7.35 -0.15 0.50 texture: color 0.68 0.62 0.50 :end :end
Cone: start -7.60 0.40 0 end -7.60 0.40 1.00 radius start 0.3 end 0 texture: color 0.75 0.54 0.65 :end :end
Box: corners -7.85 0.95 0 -7.35 1.45 1.10 texture: color 0.83 0.47 0.80 :end :end
Cone: start -7.60 2.00 0 end -7.60 2.00 0.60 radius start 0.3 end 0 texture: color 0.91 0.39 0.45 :end :end
Box: corners -7.85 2.55 0 -7.35 3.05 0.70 texture: color 0.99 0.31 0.60 :end :end
Cone: start -7.60 3.60 0 end -7.60 3.60 1.20 radius start 0.3 end 0 texture: color 0.36 0.94 0.75 :end :end
Box: corners -7.85 4.15 0 -7.35 4.65 0.30 texture: color 0.44 0.86 0.40 :end :end
Cone: start -7.60 5.20 0 end -7.60 5.20 0.80 radius start 0.3 end 0 texture: color 0.52 0.78 0.55 :end :end
Box: corners -7.85 5.75 0 -7.35 6.25 0.90 texture: color 0.59 0.71 0.70 :end :end
Cone: start -7.60 6.80 0 end -7.60 6.80 1.40 radius start 0.3 end 0 texture: color 0.67 0.63 0.85 :end :end
Box: corners -7.85 7.35 0 -7.35 7.85 0.50 texture: color 0.75 0.55 0.50 :end :end
Cone: start -7.60 8.40 0 end -7.60 8.40 1.00 radius start 0.3 end 0 texture: color 0.82 0.47 0.65 :end :end
Box: corners -7.85 8.95 0 -7.35 9.45 1.10 texture: color 0.90 0.40 0.80 :end :end
Cone: start -7.60 10.00 0 end -7.60 10.00 0.60 radius start 0.3 end 0 texture: color 0.98 0.32 0.45 :end :end
Box: corners -7.85 10.55 0 -7.35 11.05 0.70 texture: color 0.36 0.94 0.60 :end :end
Cone: start -7.60 11.60 0 end -7.60 11.60 1.20 radius start 0.3 end 0 texture: color 0.43 0.87 0.75 :end :end
Box: corners -7.85 12.15 0 -7.35 12.65 0.30 texture: color 0.51 0.79 0.40 :end :end
Cone: start -7.60 13.20 0 end -7.60 13.20 0.80 radius start 0.3 end 0 texture: color 0.59 0.71 0.55 :end :end
Box: corners -7.85 13.75 0 -7.35 14.25 0.90 texture: color 0.66 0.64 0.70 :end :end
Cone: start -7.60 14.80 0 end -7.60 14.80 1.40 radius start 0.3 end 0 texture: color 0.74 0.56 0.85 :end :end
Box: corners -7.85 15.35 0 -7.35 15.85 0.50 texture: color 0.82 0.48 0.50 :end :end
Cone: start -7.60 16.40 0 end -7.60 16.40 1.00 radius start 0.3 end 0 texture: color 0.90 0.41 0.65 :end :end
Box: corners -7.85 16.95 0 -7.35 17.45 1.10 texture: color 0.97 0.33 0.80 :end :end
Cone: start -7.60 18.00 0 end -7.60 18.00 0.60 radius start 0.3 end 0 texture: color 0.35 0.95 0.45 :end :end
Box: corners -7.85 18.55 0 -7.35 19.05 0.70 texture: color 0.43 0.87 0.60 :end :end
Cone: start -7.60 19.60 0 end -7.60 19.60 1.20 radius start 0.3 end 0 texture: color 0.50 0.80 0.75 :end :end
Box: corners -7.85 20.15 0 -7.35 20.65 0.30 texture: color 0.58 0.72 0.40 :end :end
Cone: start -7.60 21.20 0 end -7.60 21.20 0.80 radius start 0.3 end 0 texture: color 0.66 0.64 0.55 :end :end
Box: corners -7.85 21.75 0 -7.35 22.25 0.90 texture: color 0.73 0.57 0.70 :end :end
Cone: start -7.60 22.80 0 end -7.60 22.80 1.40 radius start 0.3 end 0 texture: color 0.81 0.49 0.85 :end :end
Box: corners -7.85 23.35 0 -7.35 23.85 0.50 texture: color 0.89 0.41 0.50 :end :end
Cone: start -7.60 24.40 0 end -7.60 24.40 1.00 radius start 0.3 end 0 texture: color 0.96 0.34 0.65 :end :end
Box: corners -7.85 24.95 0 -7.35 25.45 1.10 texture: color 0.34 0.96 0.80 :end :end
Cone: start -7.60 26.00 0 end -7.60 26.00 0.60 radius start 0.3 end 0 texture: color 0.42 0.88 0.45 :end :end
Box: corners -7.85 26.55 0 -7.35 27.05 0.70 texture: color 0.50 0.80 0.60 :end :end
Cone: start -7.60 27.60 0 end -7.60 27.60 1.20 radius start 0.3 end 0 texture: color 0.57 0.73 0.75 :end :end
Box: corners -7.85 28.15 0 -7.35 28.65 0.30 texture: color 0.65 0.65 0.40 :end :end
Cone: start -7.60 29.20 0 end -7.60 29.20 0.80 radius start 0.3 end 0 texture: color 0.73 0.57 0.55 :end :end
Box: corners -7.85 29.75 0 -7.35 30.25 0.90 texture: color 0.80 0.50 0.70 :end :end
Cone: start -7.60 30.80 0 end -7.60 30.80 1.40 radius start 0.3 end 0 texture: color 0.88 0.42 0.85 :end :end
Box: corners -7.85 31.35 0 -7.35 31.85 0.50 texture: color 0.96 0.34 0.50 :end :end
Sphere: centre -6.80 -7.60 0.36 radius 0.3 texture: color 0.94 0.36 0.50 :end :end
Cylinder: start -6.80 -6.80 0 end -6.80 -6.80 0.90 radius 0.2 texture: color 0.32 0.98 0.65 :end :end
Sphere: centre -6.80 -6.00 0.54 radius 0.3 texture: color 0.40 0.90 0.80 :end :end
Cylinder: start -6.80 -5.20 0 end -6.80 -5.20 0.50 radius 0.2 texture: color 0.47 0.82 0.45 :end :end
Sphere: centre -6.80 -4.40 0.42 radius 0.3 texture: color 0.55 0.75 0.60 :end :end
Cylinder: start -6.80 -3.60 0 end -6.80 -3.60 1.10 radius 0.2 texture: color 0.63 0.67 0.75 :end :end
Sphere: centre -6.80 -2.80 0.30 radius 0.3 texture: color 0.71 0.59 0.40 :end :end
Cylinder: start -6.80 -2.00 0 end -6.80 -2.00 0.70 radius 0.2 texture: color 0.78 0.52 0.55 :end :end
Sphere: centre -6.80 -1.20 0.48 radius 0.3 texture: color 0.86 0.44 0.70 :end :end
Cylinder: start -6.80 -0.40 0 end -6.80 -0.40 1.30 radius 0.2 texture: color 0.94 0.36 0.85 :end :end
Sphere: centre -6.80 0.40 0.36 radius 0.3 texture: color 0.31 0.99 0.50 :end :end
Cylinder: start -6.80 1.20 0 end -6.80 1.20 0.90 radius 0.2 texture: color 0.39 0.91 0.65 :end :end
Sphere: centre -6.80 2.00 0.54 radius 0.3 texture: color 0.47 0.83 0.80 :end :end
Cylinder: start -6.80 2.80 0 end -6.80 2.80 0.50 radius 0.2 texture: color 0.54 0.75 0.45 :end :end
Sphere: centre -6.80 3.60 0.42 radius 0.3 texture: color 0.62 0.68 0.60 :end :end
Cylinder: start -6.80 4.40 0 end -6.80 4.40 1.10 radius 0.2 texture: color 0.70 0.60 0.75 :end :end
Sphere: centre -6.80 5.20 0.30 radius 0.3 texture: color 0.78 0.52 0.40 :end :end
Cylinder: start -6.80 6.00 0 end -6.80 6.00 0.70 radius 0.2 texture: color 0.85 0.45 0.55 :end :end
Sphere: centre -6.80 6.80 0.48 radius 0.3 texture: color 0.93 0.37 0.70 :end :end
Cylinder: start -6.80 7.60 0 end -6.80 7.60 1.30 radius 0.2 texture: color 0.31 0.99 0.85 :end :end
Sphere: centre -6.80 8.40 0.36 radius 0.3 texture: color 0.38 0.92 0.50 :end :end
Cylinder: start -6.80 9.20 0 end -6.80 9.20 0.90 radius 0.2 texture: color 0.46 0.84 0.65 :end :end
Sphere: centre -6.80 10.00 0.54 radius 0.3 texture: color 0.54 0.76 0.80 :end :end
Cylinder: start -6.80 10.80 0 end -6.80 10.80 0.50 radius 0.2 texture: color 0.61 0.69 0.45 :end :end
Sphere: centre -6.80 11.60 0.42 radius 0.3 texture: color 0.69 0.61 0.60 :end :end
Cylinder: start -6.80 12.40 0 end -6.80 12.40 1.10 radius 0.2 texture: color 0.77 0.53 0.75 :end :end
Sphere: centre -6.80 13.20 0.30 radius 0.3 texture: color 0.85 0.45 0.40 :end :end
Cylinder: start -6.80 14.00 0 end -6.80 14.00 0.70 radius 0.2 texture: color 0.92 0.38 0.55 :end :end
Sphere: centre -6.80 14.80 0.48 radius 0.3 texture: color 0.30 1.00 0.70 :end :end
Cylinder: start -6.80 15.60 0 end -6.80 15.60 1.30 radius 0.2 texture: color 0.38 0.92 0.85 :end :end
Sphere: centre -6.80 16.40 0.36 radius 0.3 texture: color 0.45 0.85 0.50 :end :end
Cylinder: start -6.80 17.20 0 end -6.80 17.20 0.90 radius 0.2 texture: color 0.53 0.77 0.65 :end :end
Sphere: centre -6.80 18.00 0.54 radius 0.3 texture: color 0.61 0.69 0.80 :end :end
Cylinder: start -6.80 18.80 0 end -6.80 18.80 0.50 radius 0.2 texture: color 0.69 0.61 0.45 :end :end
Sphere: centre -6.80 19.60 0.42 radius 0.3 texture: color 0.76 0.54 0.60 :end :end
Cylinder: start -6.80 20.40 0 end -6.80 20.40 1.10 radius 0.2 texture: color 0.84 0.46 0.75 :end :end
Sphere: centre -6.80 21.20 0.30 radius 0.3 texture: color 0.92 0.38 0.40 :end :end
Cylinder: start -6.80 22.00 0 end -6.80 22.00 0.70 radius 0.2 texture: color 0.99 0.31 0.55 :end :end
Sphere: centre -6.80 22.80 0.48 radius 0.3 texture: color 0.37 0.93 0.70 :end :end
Cylinder: start -6.80 23.60 0 end -6.80 23.60 1.30 radius 0.2 texture: color 0.45 0.85 0.85 :end :end
Sphere: centre -6.80 24.40 0.36 radius 0.3 texture: color 0.52 0.78 0.50 :end :end
Cylinder: start -6.80 25.20 0 end -6.80 25.20 0.90 radius 0.2 texture: color 0.60 0.70 0.65 :end :end
Sphere: centre -6.80 26.00 0.54 radius 0.3 texture: color 0.68 0.62 0.80 :end :end
Cylinder: start -6.80 26.80 0 end -6.80 26.80 0.50 radius 0.2 texture: color 0.75 0.54 0.45 :end :end
Sphere: centre -6.80 27.60 0.42 radius 0.3 texture: color 0.83 0.47 0.60 :end :end
Cylinder: start -6.80 28.40 0 end -6.80 28.40 1.10 radius 0.2 texture: color 0.91 0.39 0.75 :end :end
Sphere: centre -6.80 29.20 0.30 radius 0.3 texture: color 0.99 0.31 0.40 :end :end
Cylinder: start -6.80 30.00 0 end -6.80 30.00 0.70 radius 0.2 texture: color 0.36 0.94 0.55 :end :end
Sphere: centre -6.80 30.80 0.48 radius 0.3 texture: color 0.44 0.86 0.70 :end :end
Cylinder: start -6.80 31.60 0 end -6.80 31.60 1.30 radius 0.2 texture: color 0.52 0.78 0.85 :end :end
Box: corners -6.25 -7.85 0 -5.75 -7.35 1.20 texture: color 0.50 0.80 0.85 :end :end
Cone: start -6.00 -6.80 0 end -6.00 -6.80 0.70 radius start 0.3 end 0 texture: color 0.58 0.72 0.50 :end :end
Box: corners -6.25 -6.25 0 -5.75 -5.75 0.80 texture: color 0.66 0.64 0.65 :end :end
Cone: start -6.00 -5.20 0 end -6.00 -5.20 1.30 radius start 0.3 end 0 texture: color 0.73 0.57 0.80 :end :end
Box: corners -6.25 -4.65 0 -5.75 -4.15 0.40 texture: color 0.81 0.49 0.45 :end :end
Cone: start -6.00 -3.60 0 end -6.00 -3.60 0.90 radius start 0.3 end 0 texture: color 0.89 0.41 0.60 :end :end
Box: corners -6.25 -3.05 0 -5.75 -2.55 1.00 texture: color 0.96 0.34 0.75 :end :end
Cone: start -6.00 -2.00 0 end -6.00 -2.00 0.50 radius start 0.3 end 0 texture: color 0.34 0.96 0.40 :end :end
Box: corners -6.25 -1.45 0 -5.75 -0.95 0.60 texture: color 0.42 0.88 0.55 :end :end
Cone: start -6.00 -0.40 0 end -6.00 -0.40 1.10 radius start 0.3 end 0 texture: color 0.50 0.80 0.70 :end :end
Box: corners -6.25 0.15 0 -5.75 0.65 1.20 texture: color 0.57 0.73 0.85 :end :end
Cone: start -6.00 1.20 0 end -6.00 1.20 0.70 radius start 0.3 end 0 texture: color 0.65 0.65 0.50 :end :end
Box: corners -6.25 1.75 0 -5.75 2.25 0.80 texture: color 0.73 0.57 0.65 :end :end
Cone: start -6.00 2.80 0 end -6.00 2.80 1.30 radius start 0.3 end 0 texture: color 0.80 0.50 0.80 :end :end
Box: corners -6.25 3.35 0 -5.75 3.85 0.40 texture: color 0.88 0.42 0.45 :end :end
Cone: start -6.00 4.40 0 end -6.00 4.40 0.90 radius start 0.3 end 0 texture: color 0.96 0.34 0.60 :end :end
Box: corners -6.25 4.95 0 -5.75 5.45 1.00 texture: color 0.33 0.96 0.75 :end :end
Cone: start -6.00 6.00 0 end -6.00 6.00 0.50 radius start 0.3 end 0 texture: color 0.41 0.89 0.40 :end :end
Box: corners -6.25 6.55 0 -5.75 7.05 0.60 texture: color 0.49 0.81 0.55 :end :end
Cone: start -6.00 7.60 0 end -6.00 7.60 1.10 radius start 0.3 end 0 texture: color 0.57 0.73 0.70 :end :end
Box: corners -6.25 8.15 0 -5.75 8.65 1.20 texture: color 0.64 0.66 0.85 :end :end
Cone: start -6.00 9.20 0 end -6.00 9.20 0.70 radius start 0.3 end 0 texture: color 0.72 0.58 0.50 :end :end
Box: corners -6.25 9.75 0 -5.75 10.25 0.80 texture: color 0.80 0.50 0.65 :end :end
Cone: start -6.00 10.80 0 end -6.00 10.80 1.30 radius start 0.3 end 0 texture: color 0.87 0.43 0.80 :end :end
Box: corners -6.25 11.35 0 -5.75 11.85 0.40 texture: color 0.95 0.35 0.45 :end :end
Cone: start -6.00 12.40 0 end -6.00 12.40 0.90 radius start 0.3 end 0 texture: color 0.33 0.97 0.60 :end :end
Box: corners -6.25 12.95 0 -5.75 13.45 1.00 texture: color 0.40 0.90 0.75 :end :end
Cone: start -6.00 14.00 0 end -6.00 14.00 0.50 radius start 0.3 end 0 texture: color 0.48 0.82 0.40 :end :end
Box: corners -6.25 14.55 0 -5.75 15.05 0.60 texture: color 0.56 0.74 0.55 :end :end
Cone: start -6.00 15.60 0 end -6.00 15.60 1.10 radius start 0.3 end 0 texture: color 0.64 0.66 0.70 :end :end
Box: corners -6.25 16.15 0 -5.75 16.65 1.20 texture: color 0.71 0.59 0.85 :end :end
Cone: start -6.00 17.20 0 end -6.00 17.20 0.70 radius start 0.3 end 0 texture: color 0.79 0.51 0.50 :end :end
Box: corners -6.25 17.75 0 -5.75 18.25 0.80 texture: color 0.87 0.43 0.65 :end :end
Cone: start -6.00 18.80 0 end -6.00 18.80 1.30 radius start 0.3 end 0 texture: color 0.94 0.36 0.80 :end :end
Box: corners -6.25 19.35 0 -5.75 19.85 0.40 texture: color 0.32 0.98 0.45 :end :end
Cone: start -6.00 20.40 0 end -6.00 20.40 0.90 radius start 0.3 end 0 texture: color 0.40 0.90 0.60 :end :end
Box: corners -6.25 20.95 0 -5.75 21.45 1.00 texture: color 0.47 0.82 0.75 :end :end
Cone: start -6.00 22.00 0 end -6.00 22.00 0.50 radius start 0.3 end 0 texture: color 0.55 0.75 0.40 :end :end
Box: corners -6.25 22.55 0 -5.75 23.05 0.60 texture: color 0.63 0.67 0.55 :end :end
Cone: start -6.00 23.60 0 end -6.00 23.60 1.10 radius start 0.3 end 0 texture: color 0.71 0.59 0.70 :end :end
Box: corners -6.25 24.15 0 -5.75 24.65 1.20 texture: color 0.78 0.52 0.85 :end :end
Cone: start -6.00 25.20 0 end -6.00 25.20 0.70 radius start 0.3 end 0 texture: color 0.86 0.44 0.50 :end :end
Box: corners -6.25 25.75 0 -5.75 26.25 0.80 texture: color 0.94 0.36 0.65 :end :end
Cone: start -6.00 26.80 0 end -6.00 26.80 1.30 radius start 0.3 end 0 texture: color 0.31 0.99 0.80 :end :end
Box: corners -6.25 27.35 0 -5.75 27.85 0.40 texture: color 0.39 0.91 0.45 :end :end
Cone: start -6.00 28.40 0 end -6.00 28.40 0.90 radius start 0.3 end 0 texture: color 0.47 0.83 0.60 :end :end
Box: corners -6.25 28.95 0 -5.75 29.45 1.00 texture: color 0.54 0.75 0.75 :end :end
Cone: start -6.00 30.00 0 end -6.00 30.00 0.50 radius start 0.3 end 0 texture: color 0.62 0.68 0.40 :end :end
Box: corners -6.25 30.55 0 -5.75 31.05 0.60 texture: color 0.70 0.60 0.55 :end :end
Cone: start -6.00 31.60 0 end -6.00 31.60 1.10 radius start 0.3 end 0 texture: color 0.78 0.52 0.70 :end :end
Cylinder: start -5.20 -7.60 0 end -5.20 -7.60 1.00 radius 0.2 texture: color 0.76 0.54 0.70 :end :end
Sphere: centre -5.20 -6.80 0.57 radius 0.3 texture: color 0.84 0.46 0.85 :end :end
Cylinder: start -5.20 -6.00 0 end -5.20 -6.00 0.60 radius 0.2 texture: color 0.92 0.38 0.50 :end :end
Sphere: centre -5.20 -5.20 0.45 radius 0.3 texture: color 0.99 0.31 0.65 :end :end
Cylinder: start -5.20 -4.40 0 end -5.20 -4.40 1.20 radius 0.2 texture: color 0.37 0.93 0.80 :end :end
Sphere: centre -5.20 -3.60 0.33 radius 0.3 texture: color 0.45 0.85 0.45 :end :end
Cylinder: start -5.20 -2.80 0 end -5.20 -2.80 0.80 radius 0.2 texture: color 0.52 0.78 0.60 :end :end
Sphere: centre -5.20 -2.00 0.51 radius 0.3 texture: color 0.60 0.70 0.75 :end :end
Cylinder: start -5.20 -1.20 0 end -5.20 -1.20 0.40 radius 0.2 texture: color 0.68 0.62 0.40 :end :end
Sphere: centre -5.20 -0.40 0.39 radius 0.3 texture: color 0.75 0.54 0.55 :end :end
Cylinder: start -5.20 0.40 0 end -5.20 0.40 1.00 radius 0.2 texture: color 0.83 0.47 0.70 :end :end
Sphere: centre -5.20 1.20 0.57 radius 0.3 texture: color 0.91 0.39 0.85 :end :end
Cylinder: start -5.20 2.00 0 end -5.20 2.00 0.60 radius 0.2 texture: color 0.99 0.31 0.50 :end :end
Sphere: centre -5.20 2.80 0.45 radius 0.3 texture: color 0.36 0.94 0.65 :end :end
Cylinder: start -5.20 3.60 0 end -5.20 3.60 1.20 radius 0.2 texture: color 0.44 0.86 0.80 :end :end
Sphere: centre -5.20 4.40 0.33 radius 0.3 texture: color 0.52 0.78 0.45 :end :end
Cylinder: start -5.20 5.20 0 end -5.20 5.20 0.80 radius 0.2 texture: color 0.59 0.71 0.60 :end :end
Sphere: centre -5.20 6.00 0.51 radius 0.3 texture: color 0.67 0.63 0.75 :end :end
Cylinder: start -5.20 6.80 0 end -5.20 6.80 0.40 radius 0.2 texture: color 0.75 0.55 0.40 :end :end
Sphere: centre -5.20 7.60 0.39 radius 0.3 texture: color 0.82 0.47 0.55 :end :end
Cylinder: start -5.20 8.40 0 end -5.20 8.40 1.00 radius 0.2 texture: color 0.90 0.40 0.70 :end :end
Sphere: centre -5.20 9.20 0.57 radius 0.3 texture: color 0.98 0.32 0.85 :end :end
Cylinder: start -5.20 10.00 0 end -5.20 10.00 0.60 radius 0.2 texture: color 0.36 0.94 0.50 :end :end
Sphere: centre -5.20 10.80 0.45 radius 0.3 texture: color 0.43 0.87 0.65 :end :end
Cylinder: start -5.20 11.60 0 end -5.20 11.60 1.20 radius 0.2 texture: color 0.51 0.79 0.80 :end :end
Sphere: centre -5.20 12.40 0.33 radius 0.3 texture: color 0.59 0.71 0.45 :end :end
Cylinder: start -5.20 13.20 0 end -5.20 13.20 0.80 radius 0.2 texture: color 0.66 0.64 0.60 :end :end
Sphere: centre -5.20 14.00 0.51 radius 0.3 texture: color 0.74 0.56 0.75 :end :end
Cylinder: start -5.20 14.80 0 end -5.20 14.80 0.40 radius 0.2 texture: color 0.82 0.48 0.40 :end :end
Sphere: centre -5.20 15.60 0.39 radius 0.3 texture: color 0.90 0.41 0.55 :end :end
Cylinder: start -5.20 16.40 0 end -5.20 16.40 1.00 radius 0.2 texture: color 0.97 0.33 0.70 :end :end
Sphere: centre -5.20 17.20 0.57 radius 0.3 texture: color 0.35 0.95 0.85 :end :end
Cylinder: start -5.20 18.00 0 end -5.20 18.00 0.60 radius 0.2 texture: color 0.43 0.87 0.50 :end :end
Sphere: centre -5.20 18.80 0.45 radius 0.3 texture: color 0.50 0.80 0.65 :end :end
Cylinder: start -5.20 19.60 0 end -5.20 19.60 1.20 radius 0.2 texture: color 0.58 0.72 0.80 :end :end
Sphere: centre -5.20 20.40 0.33 radius 0.3 texture: color 0.66 0.64 0.45 :end :end
Cylinder: start -5.20 21.20 0 end -5.20 21.20 0.80 radius 0.2 texture: color 0.73 0.57 0.60 :end :end
Sphere: centre -5.20 22.00 0.51 radius 0.3 texture: color 0.81 0.49 0.75 :end :end
Cylinder: start -5.20 22.80 0 end -5.20 22.80 0.40 radius 0.2 texture: color 0.89 0.41 0.40 :end :end
Sphere: centre -5.20 23.60 0.39 radius 0.3 texture: color 0.96 0.34 0.55 :end :end
Cylinder: start -5.20 24.40 0 end -5.20 24.40 1.00 radius 0.2 texture: color 0.34 0.96 0.70 :end :end
Sphere: centre -5.20 25.20 0.57 radius 0.3 texture: color 0.42 0.88 0.85 :end :end
Cylinder: start -5.20 26.00 0 end -5.20 26.00 0.60 radius 0.2 texture: color 0.50 0.80 0.50 :end :end
Sphere: centre -5.20 26.80 0.45 radius 0.3 texture: color 0.57 0.73 0.65 :end :end
Cylinder: start -5.20 27.60 0 end -5.20 27.60 1.20 radius 0.2 texture: color 0.65 0.65 0.80 :end :end
Sphere: centre -5.20 28.40 0.33 radius 0.3 texture: color 0.73 0.57 0.45 :end :end
Cylinder: start -5.20 29.20 0 end -5.20 29.20 0.80 radius 0.2 texture: color 0.80 0.50 0.60 :end :end
Sphere: centre -5.20 30.00 0.51 radius 0.3 texture: color 0.88 0.42 0.75 :end :end
Cylinder: start -5.20 30.80 0 end -5.20 30.80 0.40 radius 0.2 texture: color 0.96 0.34 0.40 :end :end
Sphere: centre -5.20 31.60 0.39 radius 0.3 texture: color 0.33 0.96 0.55 :end :end
Cone: start -4.40 -7.60 0 end -4.40 -7.60 0.80 radius start 0.3 end 0 texture: color 0.32 0.98 0.55 :end :end
Box: corners -4.65 -7.05 0 -4.15 -6.55 0.90 texture: color 0.40 0.90 0.70 :end :end
Cone: start -4.40 -6.00 0 end -4.40 -6.00 1.40 radius start 0.3 end 0 texture: color 0.47 0.82 0.85 :end :end
Box: corners -4.65 -5.45 0 -4.15 -4.95 0.50 texture: color 0.55 0.75 0.50 :end :end
Cone: start -4.40 -4.40 0 end -4.40 -4.40 1.00 radius start 0.3 end 0 texture: color 0.63 0.67 0.65 :end :end
Box: corners -4.65 -3.85 0 -4.15 -3.35 1.10 texture: color 0.71 0.59 0.80 :end :end
Cone: start -4.40 -2.80 0 end -4.40 -2.80 0.60 radius start 0.3 end 0 texture: color 0.78 0.52 0.45 :end :end
Box: corners -4.65 -2.25 0 -4.15 -1.75 0.70 texture: color 0.86 0.44 0.60 :end :end
Cone: start -4.40 -1.20 0 end -4.40 -1.20 1.20 radius start 0.3 end 0 texture: color 0.94 0.36 0.75 :end :end
Box: corners -4.65 -0.65 0 -4.15 -0.15 0.30 texture: color 0.31 0.99 0.40 :end :end
Cone: start -4.40 0.40 0 end -4.40 0.40 0.80 radius start 0.3 end 0 texture: color 0.39 0.91 0.55 :end :end
Box: corners -4.65 0.95 0 -4.15 1.45 0.90 texture: color 0.47 0.83 0.70 :end :end
Cone: start -4.40 2.00 0 end -4.40 2.00 1.40 radius start 0.3 end 0 texture: color 0.54 0.75 0.85 :end :end
Box: corners -4.65 2.55 0 -4.15 3.05 0.50 texture: color 0.62 0.68 0.50 :end :end
Cone: start -4.40 3.60 0 end -4.40 3.60 1.00 radius start 0.3 end 0 texture: color 0.70 0.60 0.65 :end :end
Box: corners -4.65 4.15 0 -4.15 4.65 1.10 texture: color 0.78 0.52 0.80 :end :end
Cone: start -4.40 5.20 0 end -4.40 5.20 0.60 radius start 0.3 end 0 texture: color 0.85 0.45 0.45 :end :end
Box: corners -4.65 5.75 0 -4.15 6.25 0.70 texture: color 0.93 0.37 0.60 :end :end
Cone: start -4.40 6.80 0 end -4.40 6.80 1.20 radius start 0.3 end 0 texture: color 0.31 0.99 0.75 :end :end
Box: corners -4.65 7.35 0 -4.15 7.85 0.30 texture: color 0.38 0.92 0.40 :end :end
Cone: start -4.40 8.40 0 end -4.40 8.40 0.80 radius start 0.3 end 0 texture: color 0.46 0.84 0.55 :end :end
Box: corners -4.65 8.95 0 -4.15 9.45 0.90 texture: color 0.54 0.76 0.70 :end :end
Cone: start -4.40 10.00 0 end -4.40 10.00 1.40 radius start 0.3 end 0 texture: color 0.61 0.69 0.85 :end :end
Box: corners -4.65 10.55 0 -4.15 11.05 0.50 texture: color 0.69 0.61 0.50 :end :end
Cone: start -4.40 11.60 0 end -4.40 11.60 1.00 radius start 0.3 end 0 texture: color 0.77 0.53 0.65 :end :end
Box: corners -4.65 12.15 0 -4.15 12.65 1.10 texture: color 0.85 0.45 0.80 :end :end
Cone: start -4.40 13.20 0 end -4.40 13.20 0.60 radius start 0.3 end 0 texture: color 0.92 0.38 0.45 :end :end
Box: corners -4.65 13.75 0 -4.15 14.25 0.70 texture: color 0.30 1.00 0.60 :end :end
Cone: start -4.40 14.80 0 end -4.40 14.80 1.20 radius start 0.3 end 0 texture: color 0.38 0.92 0.75 :end :end
Box: corners -4.65 15.35 0 -4.15 15.85 0.30 texture: color 0.45 0.85 0.40 :end :end
Cone: start -4.40 16.40 0 end -4.40 16.40 0.80 radius start 0.3 end 0 texture: color 0.53 0.77 0.55 :end :end
Box: corners -4.65 16.95 0 -4.15 17.45 0.90 texture: color 0.61 0.69 0.70 :end :end
Cone: start -4.40 18.00 0 end -4.40 18.00 1.40 radius start 0.3 end 0 texture: color 0.69 0.61 0.85 :end :end
Box: corners -4.65 18.55 0 -4.15 19.05 0.50 texture: color 0.76 0.54 0.50 :end :end
Cone: start -4.40 19.60 0 end -4.40 19.60 1.00 radius start 0.3 end 0 texture: color 0.84 0.46 0.65 :end :end
Box: corners -4.65 20.15 0 -4.15 20.65 1.10 texture: color 0.92 0.38 0.80 :end :end
Cone: start -4.40 21.20 0 end -4.40 21.20 0.60 radius start 0.3 end 0 texture: color 0.99 0.31 0.45 :end :end
Box: corners -4.65 21.75 0 -4.15 22.25 0.70 texture: color 0.37 0.93 0.60 :end :end
Cone: start -4.40 22.80 0 end -4.40 22.80 1.20 radius start 0.3 end 0 texture: color 0.45 0.85 0.75 :end :end
Box: corners -4.65 23.35 0 -4.15 23.85 0.30 texture: color 0.52 0.78 0.40 :end :end
Cone: start -4.40 24.40 0 end -4.40 24.40 0.80 radius start 0.3 end 0 texture: color 0.60 0.70 0.55 :end :end
Box: corners -4.65 24.95 0 -4.15 25.45 0.90 texture: color 0.68 0.62 0.70 :end :end
Cone: start -4.40 26.00 0 end -4.40 26.00 1.40 radius start 0.3 end 0 texture: color 0.75 0.54 0.85 :end :end
Box: corners -4.65 26.55 0 -4.15 27.05 0.50 texture: color 0.83 0.47 0.50 :end :end
Cone: start -4.40 27.60 0 end -4.40 27.60 1.00 radius start 0.3 end 0 texture: color 0.91 0.39 0.65 :end :end
Box: corners -4.65 28.15 0 -4.15 28.65 1.10 texture: color 0.99 0.31 0.80 :end :end
Cone: start -4.40 29.20 0 end -4.40 29.20 0.60 radius start 0.3 end 0 texture: color 0.36 0.94 0.45 :end :end
Box: corners -4.65 29.75 0 -4.15 30.25 0.70 texture: color 0.44 0.86 0.60 :end :end
Cone: start -4.40 30.80 0 end -4.40 30.80 1.20 radius start 0.3 end 0 texture: color 0.52 0.78 0.75 :end :end
Box: corners -4.65 31.35 0 -4.15 31.85 0.30 texture: color 0.59 0.71 0.40 :end :end
Sphere: centre -3.60 -7.60 0.30 radius 0.3 texture: color 0.58 0.72 0.40 :end :end
Cylinder: start -3.60 -6.80 0 end -3.60 -6.80 0.70 radius 0.2 texture: color 0.66 0.64 0.55 :end :end
Sphere: centre -3.60 -6.00 0.48 radius 0.3 texture: color 0.73 0.57 0.70 :end :end
Cylinder: start -3.60 -5.20 0 end -3.60 -5.20 1.30 radius 0.2 texture: color 0.81 0.49 0.85 :end :end
Sphere: centre -3.60 -4.40 0.36 radius 0.3 texture: color 0.89 0.41 0.50 :end :end
Cylinder: start -3.60 -3.60 0 end -3.60 -3.60 0.90 radius 0.2 texture: color 0.96 0.34 0.65 :end :end
Sphere: centre -3.60 -2.80 0.54 radius 0.3 texture: color 0.34 0.96 0.80 :end :end
Cylinder: start -3.60 -2.00 0 end -3.60 -2.00 0.50 radius 0.2 texture: color 0.42 0.88 0.45 :end :end
Sphere: centre -3.60 -1.20 0.42 radius 0.3 texture: color 0.50 0.80 0.60 :end :end
Cylinder: start -3.60 -0.40 0 end -3.60 -0.40 1.10 radius 0.2 texture: color 0.57 0.73 0.75 :end :end
Sphere: centre -3.60 0.40 0.30 radius 0.3 texture: color 0.65 0.65 0.40 :end :end
Cylinder: start -3.60 1.20 0 end -3.60 1.20 0.70 radius 0.2 texture: color 0.73 0.57 0.55 :end :end
Sphere: centre -3.60 2.00 0.48 radius 0.3 texture: color 0.80 0.50 0.70 :end :end
Cylinder: start -3.60 2.80 0 end -3.60 2.80 1.30 radius 0.2 texture: color 0.88 0.42 0.85 :end :end
Sphere: centre -3.60 3.60 0.36 radius 0.3 texture: color 0.96 0.34 0.50 :end :end
Cylinder: start -3.60 4.40 0 end -3.60 4.40 0.90 radius 0.2 texture: color 0.33 0.96 0.65 :end :end
Sphere: centre -3.60 5.20 0.54 radius 0.3 texture: color 0.41 0.89 0.80 :end :end
Cylinder: start -3.60 6.00 0 end -3.60 6.00 0.50 radius 0.2 texture: color 0.49 0.81 0.45 :end :end
Sphere: centre -3.60 6.80 0.42 radius 0.3 texture: color 0.57 0.73 0.60 :end :end
Cylinder: start -3.60 7.60 0 end -3.60 7.60 1.10 radius 0.2 texture: color 0.64 0.66 0.75 :end :end
Sphere: centre -3.60 8.40 0.30 radius 0.3 texture: color 0.72 0.58 0.40 :end :end
Cylinder: start -3.60 9.20 0 end -3.60 9.20 0.70 radius 0.2 texture: color 0.80 0.50 0.55 :end :end
Sphere: centre -3.60 10.00 0.48 radius 0.3 texture: color 0.87 0.43 0.70 :end :end
Cylinder: start -3.60 10.80 0 end -3.60 10.80 1.30 radius 0.2 texture: color 0.95 0.35 0.85 :end :end
Sphere: centre -3.60 11.60 0.36 radius 0.3 texture: color 0.33 0.97 0.50 :end :end
Cylinder: start -3.60 12.40 0 end -3.60 12.40 0.90 radius 0.2 texture: color 0.40 0.90 0.65 :end :end
Sphere: centre -3.60 13.20 0.54 radius 0.3 texture: color 0.48 0.82 0.80 :end :end
Cylinder: start -3.60 14.00 0 end -3.60 14.00 0.50 radius 0.2 texture: color 0.56 0.74 0.45 :end :end
Sphere: centre -3.60 14.80 0.42 radius 0.3 texture: color 0.64 0.66 0.60 :end :end
Cylinder: start -3.60 15.60 0 end -3.60 15.60 1.10 radius 0.2 texture: color 0.71 0.59 0.75 :end :end
Sphere: centre -3.60 16.40 0.30 radius 0.3 texture: color 0.79 0.51 0.40 :end :end
Cylinder: start -3.60 17.20 0 end -3.60 17.20 0.70 radius 0.2 texture: color 0.87 0.43 0.55 :end :end
Sphere: centre -3.60 18.00 0.48 radius 0.3 texture: color 0.94 0.36 0.70 :end :end
Cylinder: start -3.60 18.80 0 end -3.60 18.80 1.30 radius 0.2 texture: color 0.32 0.98 0.85 :end :end
Sphere: centre -3.60 19.60 0.36 radius 0.3 texture: color 0.40 0.90 0.50 :end :end
Cylinder: start -3.60 20.40 0 end -3.60 20.40 0.90 radius 0.2 texture: color 0.47 0.82 0.65 :end :end
Sphere: centre -3.60 21.20 0.54 radius 0.3 texture: color 0.55 0.75 0.80 :end :end
Cylinder: start -3.60 22.00 0 end -3.60 22.00 0.50 radius 0.2 texture: color 0.63 0.67 0.45 :end :end
Sphere: centre -3.60 22.80 0.42 radius 0.3 texture: color 0.71 0.59 0.60 :end :end
Cylinder: start -3.60 23.60 0 end -3.60 23.60 1.10 radius 0.2 texture: color 0.78 0.52 0.75 :end :end
Sphere: centre -3.60 24.40 0.30 radius 0.3 texture: color 0.86 0.44 0.40 :end :end
Cylinder: start -3.60 25.20 0 end -3.60 25.20 0.70 radius 0.2 texture: color 0.94 0.36 0.55 :end :end
Sphere: centre -3.60 26.00 0.48 radius 0.3 texture: color 0.31 0.99 0.70 :end :end
Cylinder: start -3.60 26.80 0 end -3.60 26.80 1.30 radius 0.2 texture: color 0.39 0.91 0.85 :end :end
Sphere: centre -3.60 27.60 0.36 radius 0.3 texture: color 0.47 0.83 0.50 :end :end
Cylinder: start -3.60 28.40 0 end -3.60 28.40 0.90 radius 0.2 texture: color 0.54 0.75 0.65 :end :end
Sphere: centre -3.60 29.20 0.54 radius 0.3 texture: color 0.62 0.68 0.80 :end :end
Cylinder: start -3.60 30.00 0 end -3.60 30.00 0.50 radius 0.2 texture: color 0.70 0.60 0.45 :end :end
Sphere: centre -3.60 30.80 0.42 radius 0.3 texture: color 0.78 0.52 0.60 :end :end
Cylinder: start -3.60 31.60 0 end -3.60 31.60 1.10 radius 0.2 texture: color 0.85 0.45 0.75 :end :end
Box: corners -3.05 -7.85 0 -2.55 -7.35 1.00 texture: color 0.84 0.46 0.75 :end :end
Cone: start -2.80 -6.80 0 end -2.80 -6.80 0.50 radius start 0.3 end 0 texture: color 0.92 0.38 0.40 :end :end
Box: corners -3.05 -6.25 0 -2.55 -5.75 0.60 texture: color 0.99 0.31 0.55 :end :end
Cone: start -2.80 -5.20 0 end -2.80 -5.20 1.10 radius start 0.3 end 0 texture: color 0.37 0.93 0.70 :end :end
Box: corners -3.05 -4.65 0 -2.55 -4.15 1.20 texture: color 0.45 0.85 0.85 :end :end
Cone: start -2.80 -3.60 0 end -2.80 -3.60 0.70 radius start 0.3 end 0 texture: color 0.52 0.78 0.50 :end :end
Box: corners -3.05 -3.05 0 -2.55 -2.55 0.80 texture: color 0.60 0.70 0.65 :end :end
Cone: start -2.80 -2.00 0 end -2.80 -2.00 1.30 radius start 0.3 end 0 texture: color 0.68 0.62 0.80 :end :end
Box: corners -3.05 -1.45 0 -2.55 -0.95 0.40 texture: color 0.75 0.54 0.45 :end :end
Cone: start -2.80 -0.40 0 end -2.80 -0.40 0.90 radius start 0.3 end 0 texture: color 0.83 0.47 0.60 :end :end
Box: corners -3.05 0.15 0 -2.55 0.65 1.00 texture: color 0.91 0.39 0.75 :end :end
Cone: start -2.80 1.20 0 end -2.80 1.20 0.50 radius start 0.3 end 0 texture: color 0.99 0.31 0.40 :end :end
Box: corners -3.05 1.75 0 -2.55 2.25 0.60 texture: color 0.36 0.94 0.55 :end :end
Cone: start -2.80 2.80 0 end -2.80 2.80 1.10 radius start 0.3 end 0 texture: color 0.44 0.86 0.70 :end :end
Box: corners -3.05 3.35 0 -2.55 3.85 1.20 texture: color 0.52 0.78 0.85 :end :end
Cone: start -2.80 4.40 0 end -2.80 4.40 0.70 radius start 0.3 end 0 texture: color 0.59 0.71 0.50 :end :end
Box: corners -3.05 4.95 0 -2.55 5.45 0.80 texture: color 0.67 0.63 0.65 :end :end
Cone: start -2.80 6.00 0 end -2.80 6.00 1.30 radius start 0.3 end 0 texture: color 0.75 0.55 0.80 :end :end
Box: corners -3.05 6.55 0 -2.55 7.05 0.40 texture: color 0.82 0.47 0.45 :end :end
Cone: start -2.80 7.60 0 end -2.80 7.60 0.90 radius start 0.3 end 0 texture: color 0.90 0.40 0.60 :end :end
Box: corners -3.05 8.15 0 -2.55 8.65 1.00 texture: color 0.98 0.32 0.75 :end :end
Cone: start -2.80 9.20 0 end -2.80 9.20 0.50 radius start 0.3 end 0 texture: color 0.36 0.94 0.40 :end :end
Box: corners -3.05 9.75 0 -2.55 10.25 0.60 texture: color 0.43 0.87 0.55 :end :end
Cone: start -2.80 10.80 0 end -2.80 10.80 1.10 radius start 0.3 end 0 texture: color 0.51 0.79 0.70 :end :end
Box: corners -3.05 11.35 0 -2.55 11.85 1.20 texture: color 0.59 0.71 0.85 :end :end
Cone: start -2.80 12.40 0 end -2.80 12.40 0.70 radius start 0.3 end 0 texture: color 0.66 0.64 0.50 :end :end
Box: corners -3.05 12.95 0 -2.55 13.45 0.80 texture: color 0.74 0.56 0.65 :end :end
Cone: start -2.80 14.00 0 end -2.80 14.00 1.30 radius start 0.3 end 0 texture: color 0.82 0.48 0.80 :end :end
Box: corners -3.05 14.55 0 -2.55 15.05 0.40 texture: color 0.90 0.41 0.45 :end :end
Cone: start -2.80 15.60 0 end -2.80 15.60 0.90 radius start 0.3 end 0 texture: color 0.97 0.33 0.60 :end :end
Box: corners -3.05 16.15 0 -2.55 16.65 1.00 texture: color 0.35 0.95 0.75 :end :end
Cone: start -2.80 17.20 0 end -2.80 17.20 0.50 radius start 0.3 end 0 texture: color 0.43 0.87 0.40 :end :end
Box: corners -3.05 17.75 0 -2.55 18.25 0.60 texture: color 0.50 0.80 0.55 :end :end
Cone: start -2.80 18.80 0 end -2.80 18.80 1.10 radius start 0.3 end 0 texture: color 0.58 0.72 0.70 :end :end
Box: corners -3.05 19.35 0 -2.55 19.85 1.20 texture: color 0.66 0.64 0.85 :end :end
Cone: start -2.80 20.40 0 end -2.80 20.40 0.70 radius start 0.3 end 0 texture: color 0.73 0.57 0.50 :end :end
Box: corners -3.05 20.95 0 -2.55 21.45 0.80 texture: color 0.81 0.49 0.65 :end :end
Cone: start -2.80 22.00 0 end -2.80 22.00 1.30 radius start 0.3 end 0 texture: color 0.89 0.41 0.80 :end :end
Box: corners -3.05 22.55 0 -2.55 23.05 0.40 texture: color 0.96 0.34 0.45 :end :end
Cone: start -2.80 23.60 0 end -2.80 23.60 0.90 radius start 0.3 end 0 texture: color 0.34 0.96 0.60 :end :end
Box: corners -3.05 24.15 0 -2.55 24.65 1.00 texture: color 0.42 0.88 0.75 :end :end
Cone: start -2.80 25.20 0 end -2.80 25.20 0.50 radius start 0.3 end 0 texture: color 0.50 0.80 0.40 :end :end
Box: corners -3.05 25.75 0 -2.55 26.25 0.60 texture: color 0.57 0.73 0.55 :end :end
Cone: start -2.80 26.80 0 end -2.80 26.80 1.10 radius start 0.3 end 0 texture: color 0.65 0.65 0.70 :end :end
Box: corners -3.05 27.35 0 -2.55 27.85 1.20 texture: color 0.73 0.57 0.85 :end :end
Cone: start -2.80 28.40 0 end -2.80 28.40 0.70 radius start 0.3 end 0 texture: color 0.80 0.50 0.50 :end :end
Box: corners -3.05 28.95 0 -2.55 29.45 0.80 texture: color 0.88 0.42 0.65 :end :end
Cone: start -2.80 30.00 0 end -2.80 30.00 1.30 radius start 0.3 end 0 texture: color 0.96 0.34 0.80 :end :end
Box: corners -3.05 30.55 0 -2.55 31.05 0.40 texture: color 0.33 0.96 0.45 :end :end
Cone: start -2.80 31.60 0 end -2.80 31.60 0.90 radius start 0.3 end 0 texture: color 0.41 0.89 0.60 :end :end
Cylinder: start -2.00 -7.60 0 end -2.00 -7.60 0.80 radius 0.2 texture: color 0.40 0.90 0.60 :end :end
Sphere: centre -2.00 -6.80 0.51 radius 0.3 texture: color 0.47 0.82 0.75 :end :end
Cylinder: start -2.00 -6.00 0 end -2.00 -6.00 0.40 radius 0.2 texture: color 0.55 0.75 0.40 :end :end
Sphere: centre -2.00 -5.20 0.39 radius 0.3 texture: color 0.63 0.67 0.55 :end :end
Cylinder: start -2.00 -4.40 0 end -2.00 -4.40 1.00 radius 0.2 texture: color 0.71 0.59 0.70 :end :end
Sphere: centre -2.00 -3.60 0.57 radius 0.3 texture: color 0.78 0.52 0.85 :end :end
Cylinder: start -2.00 -2.80 0 end -2.00 -2.80 0.60 radius 0.2 texture: color 0.86 0.44 0.50 :end :end
Sphere: centre -2.00 -2.00 0.45 radius 0.3 texture: color 0.94 0.36 0.65 :end :end
Cylinder: start -2.00 -1.20 0 end -2.00 -1.20 1.20 radius 0.2 texture: color 0.31 0.99 0.80 :end :end
Sphere: centre -2.00 -0.40 0.33 radius 0.3 texture: color 0.39 0.91 0.45 :end :end
Cylinder: start -2.00 0.40 0 end -2.00 0.40 0.80 radius 0.2 texture: color 0.47 0.83 0.60 :end :end
Sphere: centre -2.00 1.20 0.51 radius 0.3 texture: color 0.54 0.75 0.75 :end :end
Cylinder: start -2.00 2.00 0 end -2.00 2.00 0.40 radius 0.2 texture: color 0.62 0.68 0.40 :end :end
Sphere: centre -2.00 2.80 0.39 radius 0.3 texture: color 0.70 0.60 0.55 :end :end
Cylinder: start -2.00 3.60 0 end -2.00 3.60 1.00 radius 0.2 texture: color 0.78 0.52 0.70 :end :end
Sphere: centre -2.00 4.40 0.57 radius 0.3 texture: color 0.85 0.45 0.85 :end :end
Cylinder: start -2.00 5.20 0 end -2.00 5.20 0.60 radius 0.2 texture: color 0.93 0.37 0.50 :end :end
Sphere: centre -2.00 6.00 0.45 radius 0.3 texture: color 0.31 0.99 0.65 :end :end
Cylinder: start -2.00 6.80 0 end -2.00 6.80 1.20 radius 0.2 texture: color 0.38 0.92 0.80 :end :end
Sphere: centre -2.00 7.60 0.33 radius 0.3 texture: color 0.46 0.84 0.45 :end :end
Cylinder: start -2.00 8.40 0 end -2.00 8.40 0.80 radius 0.2 texture: color 0.54 0.76 0.60 :end :end
Sphere: centre -2.00 9.20 0.51 radius 0.3 texture: color 0.61 0.69 0.75 :end :end
Cylinder: start -2.00 10.00 0 end -2.00 10.00 0.40 radius 0.2 texture: color 0.69 0.61 0.40 :end :end
Sphere: centre -2.00 10.80 0.39 radius 0.3 texture: color 0.77 0.53 0.55 :end :end
Cylinder: start -2.00 11.60 0 end -2.00 11.60 1.00 radius 0.2 texture: color 0.85 0.45 0.70 :end :end
Sphere: centre -2.00 12.40 0.57 radius 0.3 texture: color 0.92 0.38 0.85 :end :end
Cylinder: start -2.00 13.20 0 end -2.00 13.20 0.60 radius 0.2 texture: color 0.30 1.00 0.50 :end :end
Sphere: centre -2.00 14.00 0.45 radius 0.3 texture: color 0.38 0.92 0.65 :end :end
Cylinder: start -2.00 14.80 0 end -2.00 14.80 1.20 radius 0.2 texture: color 0.45 0.85 0.80 :end :end
Sphere: centre -2.00 15.60 0.33 radius 0.3 texture: color 0.53 0.77 0.45 :end :end
Cylinder: start -2.00 16.40 0 end -2.00 16.40 0.80 radius 0.2 texture: color 0.61 0.69 0.60 :end :end
Sphere: centre -2.00 17.20 0.51 radius 0.3 texture: color 0.69 0.61 0.75 :end :end
Cylinder: start -2.00 18.00 0 end -2.00 18.00 0.40 radius 0.2 texture: color 0.76 0.54 0.40 :end :end
Sphere: centre -2.00 18.80 0.39 radius 0.3 texture: color 0.84 0.46 0.55 :end :end
Cylinder: start -2.00 19.60 0 end -2.00 19.60 1.00 radius 0.2 texture: color 0.92 0.38 0.70 :end :end
Sphere: centre -2.00 20.40 0.57 radius 0.3 texture: color 0.99 0.31 0.85 :end :end
Cylinder: start -2.00 21.20 0 end -2.00 21.20 0.60 radius 0.2 texture: color 0.37 0.93 0.50 :end :end
Sphere: centre -2.00 22.00 0.45 radius 0.3 texture: color 0.45 0.85 0.65 :end :end
Cylinder: start -2.00 22.80 0 end -2.00 22.80 1.20 radius 0.2 texture: color 0.52 0.78 0.80 :end :end
Sphere: centre -2.00 23.60 0.33 radius 0.3 texture: color 0.60 0.70 0.45 :end :end
Cylinder: start -2.00 24.40 0 end -2.00 24.40 0.80 radius 0.2 texture: color 0.68 0.62 0.60 :end :end
Sphere: centre -2.00 25.20 0.51 radius 0.3 texture: color 0.75 0.54 0.75 :end :end
Cylinder: start -2.00 26.00 0 end -2.00 26.00 0.40 radius 0.2 texture: color 0.83 0.47 0.40 :end :end
Sphere: centre -2.00 26.80 0.39 radius 0.3 texture: color 0.91 0.39 0.55 :end :end
Cylinder: start -2.00 27.60 0 end -2.00 27.60 1.00 radius 0.2 texture: color 0.99 0.31 0.70 :end :end
Sphere: centre -2.00 28.40 0.57 radius 0.3 texture: color 0.36 0.94 0.85 :end :end
Cylinder: start -2.00 29.20 0 end -2.00 29.20 0.60 radius 0.2 texture: color 0.44 0.86 0.50 :end :end
Sphere: centre -2.00 30.00 0.45 radius 0.3 texture: color 0.52 0.78 0.65 :end :end
Cylinder: start -2.00 30.80 0 end -2.00 30.80 1.20 radius 0.2 texture: color 0.59 0.71 0.80 :end :end
Sphere: centre -2.00 31.60 0.33 radius 0.3 texture: color 0.67 0.63 0.45 :end :end
Cone: start -1.20 -7.60 0 end -1.20 -7.60 0.60 radius start 0.3 end 0 texture: color 0.66 0.64 0.45 :end :end
Box: corners -1.45 -7.05 0 -0.95 -6.55 0.70 texture: color 0.73 0.57 0.60 :end :end
Cone: start -1.20 -6.00 0 end -1.20 -6.00 1.20 radius start 0.3 end 0 texture: color 0.81 0.49 0.75 :end :end
Box: corners -1.45 -5.45 0 -0.95 -4.95 0.30 texture: color 0.89 0.41 0.40 :end :end
Cone: start -1.20 -4.40 0 end -1.20 -4.40 0.80 radius start 0.3 end 0 texture: color 0.96 0.34 0.55 :end :end
Box: corners -1.45 -3.85 0 -0.95 -3.35 0.90 texture: color 0.34 0.96 0.70 :end :end
Cone: start -1.20 -2.80 0 end -1.20 -2.80 1.40 radius start 0.3 end 0 texture: color 0.42 0.88 0.85 :end :end
Box: corners -1.45 -2.25 0 -0.95 -1.75 0.50 texture: color 0.50 0.80 0.50 :end :end
Cone: start -1.20 -1.20 0 end -1.20 -1.20 1.00 radius start 0.3 end 0 texture: color 0.57 0.73 0.65 :end :end
Box: corners -1.45 -0.65 0 -0.95 -0.15 1.10 texture: color 0.65 0.65 0.80 :end :end
Cone: start -1.20 0.40 0 end -1.20 0.40 0.60 radius start 0.3 end 0 texture: color 0.73 0.57 0.45 :end :end
Box: corners -1.45 0.95 0 -0.95 1.45 0.70 texture: color 0.80 0.50 0.60 :end :end
Cone: start -1.20 2.00 0 end -1.20 2.00 1.20 radius start 0.3 end 0 texture: color 0.88 0.42 0.75 :end :end
Box: corners -1.45 2.55 0 -0.95 3.05 0.30 texture: color 0.96 0.34 0.40 :end :end
Cone: start -1.20 3.60 0 end -1.20 3.60 0.80 radius start 0.3 end 0 texture: color 0.33 0.96 0.55 :end :end
Box: corners -1.45 4.15 0 -0.95 4.65 0.90 texture: color 0.41 0.89 0.70 :end :end
Cone: start -1.20 5.20 0 end -1.20 5.20 1.40 radius start 0.3 end 0 texture: color 0.49 0.81 0.85 :end :end
Box: corners -1.45 5.75 0 -0.95 6.25 0.50 texture: color 0.57 0.73 0.50 :end :end
Cone: start -1.20 6.80 0 end -1.20 6.80 1.00 radius start 0.3 end 0 texture: color 0.64 0.66 0.65 :end :end
Box: corners -1.45 7.35 0 -0.95 7.85 1.10 texture: color 0.72 0.58 0.80 :end :end
Cone: start -1.20 8.40 0 end -1.20 8.40 0.60 radius start 0.3 end 0 texture: color 0.80 0.50 0.45 :end :end
Box: corners -1.45 8.95 0 -0.95 9.45 0.70 texture: color 0.87 0.43 0.60 :end :end
Cone: start -1.20 10.00 0 end -1.20 10.00 1.20 radius start 0.3 end 0 texture: color 0.95 0.35 0.75 :end :end
Box: corners -1.45 10.55 0 -0.95 11.05 0.30 texture: color 0.33 0.97 0.40 :end :end
Cone: start -1.20 11.60 0 end -1.20 11.60 0.80 radius start 0.3 end 0 texture: color 0.40 0.90 0.55 :end :end
Box: corners -1.45 12.15 0 -0.95 12.65 0.90 texture: color 0.48 0.82 0.70 :end :end
Cone: start -1.20 13.20 0 end -1.20 13.20 1.40 radius start 0.3 end 0 texture: color 0.56 0.74 0.85 :end :end
Box: corners -1.45 13.75 0 -0.95 14.25 0.50 texture: color 0.64 0.66 0.50 :end :end
Cone: start -1.20 14.80 0 end -1.20 14.80 1.00 radius start 0.3 end 0 texture: color 0.71 0.59 0.65 :end :end
Box: corners -1.45 15.35 0 -0.95 15.85 1.10 texture: color 0.79 0.51 0.80 :end :end
Cone: start -1.20 16.40 0 end -1.20 16.40 0.60 radius start 0.3 end 0 texture: color 0.87 0.43 0.45 :end :end
Box: corners -1.45 16.95 0 -0.95 17.45 0.70 texture: color 0.94 0.36 0.60 :end :end
Cone: start -1.20 18.00 0 end -1.20 18.00 1.20 radius start 0.3 end 0 texture: color 0.32 0.98 0.75 :end :end
Box: corners -1.45 18.55 0 -0.95 19.05 0.30 texture: color 0.40 0.90 0.40 :end :end
Cone: start -1.20 19.60 0 end -1.20 19.60 0.80 radius start 0.3 end 0 texture: color 0.47 0.82 0.55 :end :end
Box: corners -1.45 20.15 0 -0.95 20.65 0.90 texture: color 0.55 0.75 0.70 :end :end
Cone: start -1.20 21.20 0 end -1.20 21.20 1.40 radius start 0.3 end 0 texture: color 0.63 0.67 0.85 :end :end
Box: corners -1.45 21.75 0 -0.95 22.25 0.50 texture: color 0.71 0.59 0.50 :end :end
Cone: start -1.20 22.80 0 end -1.20 22.80 1.00 radius start 0.3 end 0 texture: color 0.78 0.52 0.65 :end :end
Box: corners -1.45 23.35 0 -0.95 23.85 1.10 texture: color 0.86 0.44 0.80 :end :end
Cone: start -1.20 24.40 0 end -1.20 24.40 0.60 radius start 0.3 end 0 texture: color 0.94 0.36 0.45 :end :end
Box: corners -1.45 24.95 0 -0.95 25.45 0.70 texture: color 0.31 0.99 0.60 :end :end
Cone: start -1.20 26.00 0 end -1.20 26.00 1.20 radius start 0.3 end 0 texture: color 0.39 0.91 0.75 :end :end
Box: corners -1.45 26.55 0 -0.95 27.05 0.30 texture: color 0.47 0.83 0.40 :end :end
Cone: start -1.20 27.60 0 end -1.20 27.60 0.80 radius start 0.3 end 0 texture: color 0.54 0.75 0.55 :end :end
Box: corners -1.45 28.15 0 -0.95 28.65 0.90 texture: color 0.62 0.68 0.70 :end :end
Cone: start -1.20 29.20 0 end -1.20 29.20 1.40 radius start 0.3 end 0 texture: color 0.70 0.60 0.85 :end :end
Box: corners -1.45 29.75 0 -0.95 30.25 0.50 texture: color 0.78 0.52 0.50 :end :end
Cone: start -1.20 30.80 0 end -1.20 30.80 1.00 radius start 0.3 end 0 texture: color 0.85 0.45 0.65 :end :end
Box: corners -1.45 31.35 0 -0.95 31.85 1.10 texture: color 0.93 0.37 0.80 :end :end
Sphere: centre -0.40 -7.60 0.54 radius 0.3 texture: color 0.92 0.38 0.80 :end :end
Cylinder: start -0.40 -6.80 0 end -0.40 -6.80 0.50 radius 0.2 texture: color 0.99 0.31 0.45 :end :end
Sphere: centre -0.40 -6.00 0.42 radius 0.3 texture: color 0.37 0.93 0.60 :end :end
Cylinder: start -0.40 -5.20 0 end -0.40 -5.20 1.10 radius 0.2 texture: color 0.45 0.85 0.75 :end :end
Sphere: centre -0.40 -4.40 0.30 radius 0.3 texture: color 0.52 0.78 0.40 :end :end
Cylinder: start -0.40 -3.60 0 end -0.40 -3.60 0.70 radius 0.2 texture: color 0.60 0.70 0.55 :end :end
Sphere: centre -0.40 -2.80 0.48 radius 0.3 texture: color 0.68 0.62 0.70 :end :end
Cylinder: start -0.40 -2.00 0 end -0.40 -2.00 1.30 radius 0.2 texture: color 0.75 0.54 0.85 :end :end
Sphere: centre -0.40 -1.20 0.36 radius 0.3 texture: color 0.83 0.47 0.50 :end :end
Cylinder: start -0.40 -0.40 0 end -0.40 -0.40 0.90 radius 0.2 texture: color 0.91 0.39 0.65 :end :end
Sphere: centre -0.40 0.40 0.54 radius 0.3 texture: color 0.99 0.31 0.80 :end :end
Cylinder: start -0.40 1.20 0 end -0.40 1.20 0.50 radius 0.2 texture: color 0.36 0.94 0.45 :end :end
Sphere: centre -0.40 2.00 0.42 radius 0.3 texture: color 0.44 0.86 0.60 :end :end
Cylinder: start -0.40 2.80 0 end -0.40 2.80 1.10 radius 0.2 texture: color 0.52 0.78 0.75 :end :end
Sphere: centre -0.40 3.60 0.30 radius 0.3 texture: color 0.59 0.71 0.40 :end :end
Cylinder: start -0.40 4.40 0 end -0.40 4.40 0.70 radius 0.2 texture: color 0.67 0.63 0.55 :end :end
Sphere: centre -0.40 5.20 0.48 radius 0.3 texture: color 0.75 0.55 0.70 :end :end
Cylinder: start -0.40 6.00 0 end -0.40 6.00 1.30 radius 0.2 texture: color 0.82 0.47 0.85 :end :end
Sphere: centre -0.40 6.80 0.36 radius 0.3 texture: color 0.90 0.40 0.50 :end :end
Cylinder: start -0.40 7.60 0 end -0.40 7.60 0.90 radius 0.2 texture: color 0.98 0.32 0.65 :end :end
Sphere: centre -0.40 8.40 0.54 radius 0.3 texture: color 0.36 0.94 0.80 :end :end
Cylinder: start -0.40 9.20 0 end -0.40 9.20 0.50 radius 0.2 texture: color 0.43 0.87 0.45 :end :end
Sphere: centre -0.40 10.00 0.42 radius 0.3 texture: color 0.51 0.79 0.60 :end :end
Cylinder: start -0.40 10.80 0 end -0.40 10.80 1.10 radius 0.2 texture: color 0.59 0.71 0.75 :end :end
Sphere: centre -0.40 11.60 0.30 radius 0.3 texture: color 0.66 0.64 0.40 :end :end
Cylinder: start -0.40 12.40 0 end -0.40 12.40 0.70 radius 0.2 texture: color 0.74 0.56 0.55 :end :end
Sphere: centre -0.40 13.20 0.48 radius 0.3 texture: color 0.82 0.48 0.70 :end :end
Cylinder: start -0.40 14.00 0 end -0.40 14.00 1.30 radius 0.2 texture: color 0.90 0.41 0.85 :end :end
Sphere: centre -0.40 14.80 0.36 radius 0.3 texture: color 0.97 0.33 0.50 :end :end
Cylinder: start -0.40 15.60 0 end -0.40 15.60 0.90 radius 0.2 texture: color 0.35 0.95 0.65 :end :end
Sphere: centre -0.40 16.40 0.54 radius 0.3 texture: color 0.43 0.87 0.80 :end :end
Cylinder: start -0.40 17.20 0 end -0.40 17.20 0.50 radius 0.2 texture: color 0.50 0.80 0.45 :end :end
Sphere: centre -0.40 18.00 0.42 radius 0.3 texture: color 0.58 0.72 0.60 :end :end
Cylinder: start -0.40 18.80 0 end -0.40 18.80 1.10 radius 0.2 texture: color 0.66 0.64 0.75 :end :end
Sphere: centre -0.40 19.60 0.30 radius 0.3 texture: color 0.73 0.57 0.40 :end :end
Cylinder: start -0.40 20.40 0 end -0.40 20.40 0.70 radius 0.2 texture: color 0.81 0.49 0.55 :end :end
Sphere: centre -0.40 21.20 0.48 radius 0.3 texture: color 0.89 0.41 0.70 :end :end
Cylinder: start -0.40 22.00 0 end -0.40 22.00 1.30 radius 0.2 texture: color 0.96 0.34 0.85 :end :end
Sphere: centre -0.40 22.80 0.36 radius 0.3 texture: color 0.34 0.96 0.50 :end :end
Cylinder: start -0.40 23.60 0 end -0.40 23.60 0.90 radius 0.2 texture: color 0.42 0.88 0.65 :end :end
Sphere: centre -0.40 24.40 0.54 radius 0.3 texture: color 0.50 0.80 0.80 :end :end
Cylinder: start -0.40 25.20 0 end -0.40 25.20 0.50 radius 0.2 texture: color 0.57 0.73 0.45 :end :end
Sphere: centre -0.40 26.00 0.42 radius 0.3 texture: color 0.65 0.65 0.60 :end :end
Cylinder: start -0.40 26.80 0 end -0.40 26.80 1.10 radius 0.2 texture: color 0.73 0.57 0.75 :end :end
Sphere: centre -0.40 27.60 0.30 radius 0.3 texture: color 0.80 0.50 0.40 :end :end
Cylinder: start -0.40 28.40 0 end -0.40 28.40 0.70 radius 0.2 texture: color 0.88 0.42 0.55 :end :end
Sphere: centre -0.40 29.20 0.48 radius 0.3 texture: color 0.96 0.34 0.70 :end :end
Cylinder: start -0.40 30.00 0 end -0.40 30.00 1.30 radius 0.2 texture: color 0.33 0.96 0.85 :end :end
Sphere: centre -0.40 30.80 0.36 radius 0.3 texture: color 0.41 0.89 0.50 :end :end
Cylinder: start -0.40 31.60 0 end -0.40 31.60 0.90 radius 0.2 texture: color 0.49 0.81 0.65 :end :end
Box: corners 0.15 -7.85 0 0.65 -7.35 0.80 texture: color 0.47 0.82 0.65 :end :end
Cone: start 0.40 -6.80 0 end 0.40 -6.80 1.30 radius start 0.3 end 0 texture: color 0.55 0.75 0.80 :end :end
Box: corners 0.15 -6.25 0 0.65 -5.75 0.40 texture: color 0.63 0.67 0.45 :end :end
Cone: start 0.40 -5.20 0 end 0.40 -5.20 0.90 radius start 0.3 end 0 texture: color 0.71 0.59 0.60 :end :end
Box: corners 0.15 -4.65 0 0.65 -4.15 1.00 texture: color 0.78 0.52 0.75 :end :end
Cone: start 0.40 -3.60 0 end 0.40 -3.60 0.50 radius start 0.3 end 0 texture: color 0.86 0.44 0.40 :end :end
Box: corners 0.15 -3.05 0 0.65 -2.55 0.60 texture: color 0.94 0.36 0.55 :end :end
Cone: start 0.40 -2.00 0 end 0.40 -2.00 1.10 radius start 0.3 end 0 texture: color 0.31 0.99 0.70 :end :end
Box: corners 0.15 -1.45 0 0.65 -0.95 1.20 texture: color 0.39 0.91 0.85 :end :end
Cone: start 0.40 -0.40 0 end 0.40 -0.40 0.70 radius start 0.3 end 0 texture: color 0.47 0.83 0.50 :end :end
Box: corners 0.15 0.15 0 0.65 0.65 0.80 texture: color 0.54 0.75 0.65 :end :end
Cone: start 0.40 1.20 0 end 0.40 1.20 1.30 radius start 0.3 end 0 texture: color 0.62 0.68 0.80 :end :end
Box: corners 0.15 1.75 0 0.65 2.25 0.40 texture: color 0.70 0.60 0.45 :end :end
Cone: start 0.40 2.80 0 end 0.40 2.80 0.90 radius start 0.3 end 0 texture: color 0.78 0.52 0.60 :end :end
Box: corners 0.15 3.35 0 0.65 3.85 1.00 texture: color 0.85 0.45 0.75 :end :end
Cone: start 0.40 4.40 0 end 0.40 4.40 0.50 radius start 0.3 end 0 texture: color 0.93 0.37 0.40 :end :end
Box: corners 0.15 4.95 0 0.65 5.45 0.60 texture: color 0.31 0.99 0.55 :end :end
Cone: start 0.40 6.00 0 end 0.40 6.00 1.10 radius start 0.3 end 0 texture: color 0.38 0.92 0.70 :end :end
Box: corners 0.15 6.55 0 0.65 7.05 1.20 texture: color 0.46 0.84 0.85 :end :end
Cone: start 0.40 7.60 0 end 0.40 7.60 0.70 radius start 0.3 end 0 texture: color 0.54 0.76 0.50 :end :end
Box: corners 0.15 8.15 0 0.65 8.65 0.80 texture: color 0.61 0.69 0.65 :end :end
Cone: start 0.40 9.20 0 end 0.40 9.20 1.30 radius start 0.3 end 0 texture: color 0.69 0.61 0.80 :end :end
Box: corners 0.15 9.75 0 0.65 10.25 0.40 texture: color 0.77 0.53 0.45 :end :end
Cone: start 0.40 10.80 0 end 0.40 10.80 0.90 radius start 0.3 end 0 texture: color 0.85 0.45 0.60 :end :end
Box: corners 0.15 11.35 0 0.65 11.85 1.00 texture: color 0.92 0.38 0.75 :end :end
Cone: start 0.40 12.40 0 end 0.40 12.40 0.50 radius start 0.3 end 0 texture: color 0.30 1.00 0.40 :end :end
Box: corners 0.15 12.95 0 0.65 13.45 0.60 texture: color 0.38 0.92 0.55 :end :end
Cone: start 0.40 14.00 0 end 0.40 14.00 1.10 radius start 0.3 end 0 texture: color 0.45 0.85 0.70 :end :end
Box: corners 0.15 14.55 0 0.65 15.05 1.20 texture: color 0.53 0.77 0.85 :end :end
Cone: start 0.40 15.60 0 end 0.40 15.60 0.70 radius start 0.3 end 0 texture: color 0.61 0.69 0.50 :end :end
Box: corners 0.15 16.15 0 0.65 16.65 0.80 texture: color 0.69 0.61 0.65 :end :end
Cone: start 0.40 17.20 0 end 0.40 17.20 1.30 radius start 0.3 end 0 texture: color 0.76 0.54 0.80 :end :end
Box: corners 0.15 17.75 0 0.65 18.25 0.40 texture: color 0.84 0.46 0.45 :end :end
Cone: start 0.40 18.80 0 end 0.40 18.80 0.90 radius start 0.3 end 0 texture: color 0.92 0.38 0.60 :end :end
Box: corners 0.15 19.35 0 0.65 19.85 1.00 texture: color 0.99 0.31 0.75 :end :end
Cone: start 0.40 20.40 0 end 0.40 20.40 0.50 radius start 0.3 end 0 texture: color 0.37 0.93 0.40 :end :end
Box: corners 0.15 20.95 0 0.65 21.45 0.60 texture: color 0.45 0.85 0.55 :end :end
Cone: start 0.40 22.00 0 end 0.40 22.00 1.10 radius start 0.3 end 0 texture: color 0.52 0.78 0.70 :end :end
Box: corners 0.15 22.55 0 0.65 23.05 1.20 texture: color 0.60 0.70 0.85 :end :end
Cone: start 0.40 23.60 0 end 0.40 23.60 0.70 radius start 0.3 end 0 texture: color 0.68 0.62 0.50 :end :end
Box: corners 0.15 24.15 0 0.65 24.65 0.80 texture: color 0.75 0.54 0.65 :end :end
Cone: start 0.40 25.20 0 end 0.40 25.20 1.30 radius start 0.3 end 0 texture: color 0.83 0.47 0.80 :end :end
Box: corners 0.15 25.75 0 0.65 26.25 0.40 texture: color 0.91 0.39 0.45 :end :end
Cone: start 0.40 26.80 0 end 0.40 26.80 0.90 radius start 0.3 end 0 texture: color 0.99 0.31 0.60 :end :end
Box: corners 0.15 27.35 0 0.65 27.85 1.00 texture: color 0.36 0.94 0.75 :end :end
Cone: start 0.40 28.40 0 end 0.40 28.40 0.50 radius start 0.3 end 0 texture: color 0.44 0.86 0.40 :end :end
Box: corners 0.15 28.95 0 0.65 29.45 0.60 texture: color 0.52 0.78 0.55 :end :end
Cone: start 0.40 30.00 0 end 0.40 30.00 1.10 radius start 0.3 end 0 texture: color 0.59 0.71 0.70 :end :end
Box: corners 0.15 30.55 0 0.65 31.05 1.20 texture: color 0.67 0.63 0.85 :end :end
Cone: start 0.40 31.60 0 end 0.40 31.60 0.70 radius start 0.3 end 0 texture: color 0.75 0.55 0.50 :end :end
Cylinder: start 1.20 -7.60 0 end 1.20 -7.60 0.60 radius 0.2 texture: color 0.73 0.57 0.50 :end :end
Sphere: centre 1.20 -6.80 0.45 radius 0.3 texture: color 0.81 0.49 0.65 :end :end
Cylinder: start 1.20 -6.00 0 end 1.20 -6.00 1.20 radius 0.2 texture: color 0.89 0.41 0.80 :end :end
Sphere: centre 1.20 -5.20 0.33 radius 0.3 texture: color 0.96 0.34 0.45 :end :end
Cylinder: start 1.20 -4.40 0 end 1.20 -4.40 0.80 radius 0.2 texture: color 0.34 0.96 0.60 :end :end
Sphere: centre 1.20 -3.60 0.51 radius 0.3 texture: color 0.42 0.88 0.75 :end :end
Cylinder: start 1.20 -2.80 0 end 1.20 -2.80 0.40 radius 0.2 texture: color 0.50 0.80 0.40 :end :end
Sphere: centre 1.20 -2.00 0.39 radius 0.3 texture: color 0.57 0.73 0.55 :end :end
Cylinder: start 1.20 -1.20 0 end 1.20 -1.20 1.00 radius 0.2 texture: color 0.65 0.65 0.70 :end :end
Sphere: centre 1.20 -0.40 0.57 radius 0.3 texture: color 0.73 0.57 0.85 :end :end
Cylinder: start 1.20 0.40 0 end 1.20 0.40 0.60 radius 0.2 texture: color 0.80 0.50 0.50 :end :end
Sphere: centre 1.20 1.20 0.45 radius 0.3 texture: color 0.88 0.42 0.65 :end :end
Cylinder: start 1.20 2.00 0 end 1.20 2.00 1.20 radius 0.2 texture: color 0.96 0.34 0.80 :end :end
Sphere: centre 1.20 2.80 0.33 radius 0.3 texture: color 0.33 0.96 0.45 :end :end
Cylinder: start 1.20 3.60 0 end 1.20 3.60 0.80 radius 0.2 texture: color 0.41 0.89 0.60 :end :end
Sphere: centre 1.20 4.40 0.51 radius 0.3 texture: color 0.49 0.81 0.75 :end :end
Cylinder: start 1.20 5.20 0 end 1.20 5.20 0.40 radius 0.2 texture: color 0.57 0.73 0.40 :end :end
Sphere: centre 1.20 6.00 0.39 radius 0.3 texture: color 0.64 0.66 0.55 :end :end
Cylinder: start 1.20 6.80 0 end 1.20 6.80 1.00 radius 0.2 texture: color 0.72 0.58 0.70 :end :end
Sphere: centre 1.20 7.60 0.57 radius 0.3 texture: color 0.80 0.50 0.85 :end :end
Cylinder: start 1.20 8.40 0 end 1.20 8.40 0.60 radius 0.2 texture: color 0.87 0.43 0.50 :end :end
Sphere: centre 1.20 9.20 0.45 radius 0.3 texture: color 0.95 0.35 0.65 :end :end
Cylinder: start 1.20 10.00 0 end 1.20 10.00 1.20 radius 0.2 texture: color 0.33 0.97 0.80 :end :end
Sphere: centre 1.20 10.80 0.33 radius 0.3 texture: color 0.40 0.90 0.45 :end :end
Cylinder: start 1.20 11.60 0 end 1.20 11.60 0.80 radius 0.2 texture: color 0.48 0.82 0.60 :end :end
Sphere: centre 1.20 12.40 0.51 radius 0.3 texture: color 0.56 0.74 0.75 :end :end
Cylinder: start 1.20 13.20 0 end 1.20 13.20 0.40 radius 0.2 texture: color 0.64 0.66 0.40 :end :end
Sphere: centre 1.20 14.00 0.39 radius 0.3 texture: color 0.71 0.59 0.55 :end :end
Cylinder: start 1.20 14.80 0 end 1.20 14.80 1.00 radius 0.2 texture: color 0.79 0.51 0.70 :end :end
Sphere: centre 1.20 15.60 0.57 radius 0.3 texture: color 0.87 0.43 0.85 :end :end
Cylinder: start 1.20 16.40 0 end 1.20 16.40 0.60 radius 0.2 texture: color 0.94 0.36 0.50 :end :end
Sphere: centre 1.20 17.20 0.45 radius 0.3 texture: color 0.32 0.98 0.65 :end :end
Cylinder: start 1.20 18.00 0 end 1.20 18.00 1.20 radius 0.2 texture: color 0.40 0.90 0.80 :end :end
Sphere: centre 1.20 18.80 0.33 radius 0.3 texture: color 0.47 0.82 0.45 :end :end
Cylinder: start 1.20 19.60 0 end 1.20 19.60 0.80 radius 0.2 texture: color 0.55 0.75 0.60 :end :end
Sphere: centre 1.20 20.40 0.51 radius 0.3 texture: color 0.63 0.67 0.75 :end :end
Cylinder: start 1.20 21.20 0 end 1.20 21.20 0.40 radius 0.2 texture: color 0.71 0.59 0.40 :end :end
Sphere: centre 1.20 22.00 0.39 radius 0.3 texture: color 0.78 0.52 0.55 :end :end
Cylinder: start 1.20 22.80 0 end 1.20 22.80 1.00 radius 0.2 texture: color 0.86 0.44 0.70 :end :end
Sphere: centre 1.20 23.60 0.57 radius 0.3 texture: color 0.94 0.36 0.85 :end :end
Cylinder: start 1.20 24.40 0 end 1.20 24.40 0.60 radius 0.2 texture: color 0.31 0.99 0.50 :end :end
Sphere: centre 1.20 25.20 0.45 radius 0.3 texture: color 0.39 0.91 0.65 :end :end
Cylinder: start 1.20 26.00 0 end 1.20 26.00 1.20 radius 0.2 texture: color 0.47 0.83 0.80 :end :end
Sphere: centre 1.20 26.80 0.33 radius 0.3 texture: color 0.54 0.75 0.45 :end :end
Cylinder: start 1.20 27.60 0 end 1.20 27.60 0.80 radius 0.2 texture: color 0.62 0.68 0.60 :end :end
Sphere: centre 1.20 28.40 0.51 radius 0.3 texture: color 0.70 0.60 0.75 :end :end
Cylinder: start 1.20 29.20 0 end 1.20 29.20 0.40 radius 0.2 texture: color 0.78 0.52 0.40 :end :end
Sphere: centre 1.20 30.00 0.39 radius 0.3 texture: color 0.85 0.45 0.55 :end :end
Cylinder: start 1.20 30.80 0 end 1.20 30.80 1.00 radius 0.2 texture: color 0.93 0.37 0.70 :end :end
Sphere: centre 1.20 31.60 0.57 radius 0.3 texture: color 0.31 0.99 0.85 :end :end
Cone: start 2.00 -7.60 0 end 2.00 -7.60 1.40 radius start 0.3 end 0 texture: color 0.99 0.31 0.85 :end :end
Box: corners 1.75 -7.05 0 2.25 -6.55 0.50 texture: color 0.37 0.93 0.50 :end :end
Cone: start 2.00 -6.00 0 end 2.00 -6.00 1.00 radius start 0.3 end 0 texture: color 0.45 0.85 0.65 :end :end
Box: corners 1.75 -5.45 0 2.25 -4.95 1.10 texture: color 0.52 0.78 0.80 :end :end
Cone: start 2.00 -4.40 0 end 2.00 -4.40 0.60 radius start 0.3 end 0 texture: color 0.60 0.70 0.45 :end :end
Box: corners 1.75 -3.85 0 2.25 -3.35 0.70 texture: color 0.68 0.62 0.60 :end :end
Cone: start 2.00 -2.80 0 end 2.00 -2.80 1.20 radius start 0.3 end 0 texture: color 0.75 0.54 0.75 :end :end
Box: corners 1.75 -2.25 0 2.25 -1.75 0.30 texture: color 0.83 0.47 0.40 :end :end
Cone: start 2.00 -1.20 0 end 2.00 -1.20 0.80 radius start 0.3 end 0 texture: color 0.91 0.39 0.55 :end :end
Box: corners 1.75 -0.65 0 2.25 -0.15 0.90 texture: color 0.99 0.31 0.70 :end :end
Cone: start 2.00 0.40 0 end 2.00 0.40 1.40 radius start 0.3 end 0 texture: color 0.36 0.94 0.85 :end :end
Box: corners 1.75 0.95 0 2.25 1.45 0.50 texture: color 0.44 0.86 0.50 :end :end
Cone: start 2.00 2.00 0 end 2.00 2.00 1.00 radius start 0.3 end 0 texture: color 0.52 0.78 0.65 :end :end
Box: corners 1.75 2.55 0 2.25 3.05 1.10 texture: color 0.59 0.71 0.80 :end :end
Cone: start 2.00 3.60 0 end 2.00 3.60 0.60 radius start 0.3 end 0 texture: color 0.67 0.63 0.45 :end :end
Box: corners 1.75 4.15 0 2.25 4.65 0.70 texture: color 0.75 0.55 0.60 :end :end
Cone: start 2.00 5.20 0 end 2.00 5.20 1.20 radius start 0.3 end 0 texture: color 0.82 0.47 0.75 :end :end
Box: corners 1.75 5.75 0 2.25 6.25 0.30 texture: color 0.90 0.40 0.40 :end :end
Cone: start 2.00 6.80 0 end 2.00 6.80 0.80 radius start 0.3 end 0 texture: color 0.98 0.32 0.55 :end :end
Box: corners 1.75 7.35 0 2.25 7.85 0.90 texture: color 0.36 0.94 0.70 :end :end
Cone: start 2.00 8.40 0 end 2.00 8.40 1.40 radius start 0.3 end 0 texture: color 0.43 0.87 0.85 :end :end
Box: corners 1.75 8.95 0 2.25 9.45 0.50 texture: color 0.51 0.79 0.50 :end :end
Cone: start 2.00 10.00 0 end 2.00 10.00 1.00 radius start 0.3 end 0 texture: color 0.59 0.71 0.65 :end :end
Box: corners 1.75 10.55 0 2.25 11.05 1.10 texture: color 0.66 0.64 0.80 :end :end
Cone: start 2.00 11.60 0 end 2.00 11.60 0.60 radius start 0.3 end 0 texture: color 0.74 0.56 0.45 :end :end
Box: corners 1.75 12.15 0 2.25 12.65 0.70 texture: color 0.82 0.48 0.60 :end :end
Cone: start 2.00 13.20 0 end 2.00 13.20 1.20 radius start 0.3 end 0 texture: color 0.90 0.41 0.75 :end :end
Box: corners 1.75 13.75 0 2.25 14.25 0.30 texture: color 0.97 0.33 0.40 :end :end
Cone: start 2.00 14.80 0 end 2.00 14.80 0.80 radius start 0.3 end 0 texture: color 0.35 0.95 0.55 :end :end
Box: corners 1.75 15.35 0 2.25 15.85 0.90 texture: color 0.43 0.87 0.70 :end :end
Cone: start 2.00 16.40 0 end 2.00 16.40 1.40 radius start 0.3 end 0 texture: color 0.50 0.80 0.85 :end :end
Box: corners 1.75 16.95 0 2.25 17.45 0.50 texture: color 0.58 0.72 0.50 :end :end
Cone: start 2.00 18.00 0 end 2.00 18.00 1.00 radius start 0.3 end 0 texture: color 0.66 0.64 0.65 :end :end
Box: corners 1.75 18.55 0 2.25 19.05 1.10 texture: color 0.73 0.57 0.80 :end :end
Cone: start 2.00 19.60 0 end 2.00 19.60 0.60 radius start 0.3 end 0 texture: color 0.81 0.49 0.45 :end :end
Box: corners 1.75 20.15 0 2.25 20.65 0.70 texture: color 0.89 0.41 0.60 :end :end
Cone: start 2.00 21.20 0 end 2.00 21.20 1.20 radius start 0.3 end 0 texture: color 0.96 0.34 0.75 :end :end
Box: corners 1.75 21.75 0 2.25 22.25 0.30 texture: color 0.34 0.96 0.40 :end :end
Cone: start 2.00 22.80 0 end 2.00 22.80 0.80 radius start 0.3 end 0 texture: color 0.42 0.88 0.55 :end :end
Box: corners 1.75 23.35 0 2.25 23.85 0.90 texture: color 0.50 0.80 0.70 :end :end
Cone: start 2.00 24.40 0 end 2.00 24.40 1.40 radius start 0.3 end 0 texture: color 0.57 0.73 0.85 :end :end
Box: corners 1.75 24.95 0 2.25 25.45 0.50 texture: color 0.65 0.65 0.50 :end :end
Cone: start 2.00 26.00 0 end 2.00 26.00 1.00 radius start 0.3 end 0 texture: color 0.73 0.57 0.65 :end :end
Box: corners 1.75 26.55 0 2.25 27.05 1.10 texture: color 0.80 0.50 0.80 :end :end
Cone: start 2.00 27.60 0 end 2.00 27.60 0.60 radius start 0.3 end 0 texture: color 0.88 0.42 0.45 :end :end
Box: corners 1.75 28.15 0 2.25 28.65 0.70 texture: color 0.96 0.34 0.60 :end :end
Cone: start 2.00 29.20 0 end 2.00 29.20 1.20 radius start 0.3 end 0 texture: color 0.33 0.96 0.75 :end :end
Box: corners 1.75 29.75 0 2.25 30.25 0.30 texture: color 0.41 0.89 0.40 :end :end
Cone: start 2.00 30.80 0 end 2.00 30.80 0.80 radius start 0.3 end 0 texture: color 0.49 0.81 0.55 :end :end
Box: corners 1.75 31.35 0 2.25 31.85 0.90 texture: color 0.57 0.73 0.70 :end :end
Sphere: centre 2.80 -7.60 0.48 radius 0.3 texture: color 0.55 0.75 0.70 :end :end
Cylinder: start 2.80 -6.80 0 end 2.80 -6.80 1.30 radius 0.2 texture: color 0.63 0.67 0.85 :end :end
Sphere: centre 2.80 -6.00 0.36 radius 0.3 texture: color 0.71 0.59 0.50 :end :end
Cylinder: start 2.80 -5.20 0 end 2.80 -5.20 0.90 radius 0.2 texture: color 0.78 0.52 0.65 :end :end
Sphere: centre 2.80 -4.40 0.54 radius 0.3 texture: color 0.86 0.44 0.80 :end :end
Cylinder: start 2.80 -3.60 0 end 2.80 -3.60 0.50 radius 0.2 texture: color 0.94 0.36 0.45 :end :end
Sphere: centre 2.80 -2.80 0.42 radius 0.3 texture: color 0.31 0.99 0.60 :end :end
Cylinder: start 2.80 -2.00 0 end 2.80 -2.00 1.10 radius 0.2 texture: color 0.39 0.91 0.75 :end :end
Sphere: centre 2.80 -1.20 0.30 radius 0.3 texture: color 0.47 0.83 0.40 :end :end
Cylinder: start 2.80 -0.40 0 end 2.80 -0.40 0.70 radius 0.2 texture: color 0.54 0.75 0.55 :end :end
Sphere: centre 2.80 0.40 0.48 radius 0.3 texture: color 0.62 0.68 0.70 :end :end
Cylinder: start 2.80 1.20 0 end 2.80 1.20 1.30 radius 0.2 texture: color 0.70 0.60 0.85 :end :end
Sphere: centre 2.80 2.00 0.36 radius 0.3 texture: color 0.78 0.52 0.50 :end :end
Cylinder: start 2.80 2.80 0 end 2.80 2.80 0.90 radius 0.2 texture: color 0.85 0.45 0.65 :end :end
Sphere: centre 2.80 3.60 0.54 radius 0.3 texture: color 0.93 0.37 0.80 :end :end
Cylinder: start 2.80 4.40 0 end 2.80 4.40 0.50 radius 0.2 texture: color 0.31 0.99 0.45 :end :end
Sphere: centre 2.80 5.20 0.42 radius 0.3 texture: color 0.38 0.92 0.60 :end :end
Cylinder: start 2.80 6.00 0 end 2.80 6.00 1.10 radius 0.2 texture: color 0.46 0.84 0.75 :end :end
Sphere: centre 2.80 6.80 0.30 radius 0.3 texture: color 0.54 0.76 0.40 :end :end
Cylinder: start 2.80 7.60 0 end 2.80 7.60 0.70 radius 0.2 texture: color 0.61 0.69 0.55 :end :end
Sphere: centre 2.80 8.40 0.48 radius 0.3 texture: color 0.69 0.61 0.70 :end :end
Cylinder: start 2.80 9.20 0 end 2.80 9.20 1.30 radius 0.2 texture: color 0.77 0.53 0.85 :end :end
Sphere: centre 2.80 10.00 0.36 radius 0.3 texture: color 0.85 0.45 0.50 :end :end
Cylinder: start 2.80 10.80 0 end 2.80 10.80 0.90 radius 0.2 texture: color 0.92 0.38 0.65 :end :end
Sphere: centre 2.80 11.60 0.54 radius 0.3 texture: color 0.30 1.00 0.80 :end :end
Cylinder: start 2.80 12.40 0 end 2.80 12.40 0.50 radius 0.2 texture: color 0.38 0.92 0.45 :end :end
Sphere: centre 2.80 13.20 0.42 radius 0.3 texture: color 0.45 0.85 0.60 :end :end
Cylinder: start 2.80 14.00 0 end 2.80 14.00 1.10 radius 0.2 texture: color 0.53 0.77 0.75 :end :end
Sphere: centre 2.80 14.80 0.30 radius 0.3 texture: color 0.61 0.69 0.40 :end :end
Cylinder: start 2.80 15.60 0 end 2.80 15.60 0.70 radius 0.2 texture: color 0.69 0.61 0.55 :end :end
Sphere: centre 2.80 16.40 0.48 radius 0.3 texture: color 0.76 0.54 0.70 :end :end
Cylinder: start 2.80 17.20 0 end 2.80 17.20 1.30 radius 0.2 texture: color 0.84 0.46 0.85 :end :end
Sphere: centre 2.80 18.00 0.36 radius 0.3 texture: color 0.92 0.38 0.50 :end :end
Cylinder: start 2.80 18.80 0 end 2.80 18.80 0.90 radius 0.2 texture: color 0.99 0.31 0.65 :end :end
Sphere: centre 2.80 19.60 0.54 radius 0.3 texture: color 0.37 0.93 0.80 :end :end
Cylinder: start 2.80 20.40 0 end 2.80 20.40 0.50 radius 0.2 texture: color 0.45 0.85 0.45 :end :end
Sphere: centre 2.80 21.20 0.42 radius 0.3 texture: color 0.52 0.78 0.60 :end :end
Cylinder: start 2.80 22.00 0 end 2.80 22.00 1.10 radius 0.2 texture: color 0.60 0.70 0.75 :end :end
Sphere: centre 2.80 22.80 0.30 radius 0.3 texture: color 0.68 0.62 0.40 :end :end
Cylinder: start 2.80 23.60 0 end 2.80 23.60 0.70 radius 0.2 texture: color 0.75 0.54 0.55 :end :end
Sphere: centre 2.80 24.40 0.48 radius 0.3 texture: color 0.83 0.47 0.70 :end :end
Cylinder: start 2.80 25.20 0 end 2.80 25.20 1.30 radius 0.2 texture: color 0.91 0.39 0.85 :end :end
Sphere: centre 2.80 26.00 0.36 radius 0.3 texture: color 0.99 0.31 0.50 :end :end
Cylinder: start 2.80 26.80 0 end 2.80 26.80 0.90 radius 0.2 texture: color 0.36 0.94 0.65 :end :end
Sphere: centre 2.80 27.60 0.54 radius 0.3 texture: color 0.44 0.86 0.80 :end :end
Cylinder: start 2.80 28.40 0 end 2.80 28.40 0.50 radius 0.2 texture: color 0.52 0.78 0.45 :end :end
Sphere: centre 2.80 29.20 0.42 radius 0.3 texture: color 0.59 0.71 0.60 :end :end
Cylinder: start 2.80 30.00 0 end 2.80 30.00 1.10 radius 0.2 texture: color 0.67 0.63 0.75 :end :end
Sphere: centre 2.80 30.80 0.30 radius 0.3 texture: color 0.75 0.55 0.40 :end :end
Cylinder: start 2.80 31.60 0 end 2.80 31.60 0.70 radius 0.2 texture: color 0.82 0.47 0.55 :end :end
Box: corners 3.35 -7.85 0 3.85 -7.35 0.60 texture: color 0.81 0.49 0.55 :end :end
Cone: start 3.60 -6.80 0 end 3.60 -6.80 1.10 radius start 0.3 end 0 texture: color 0.89 0.41 0.70 :end :end
Box: corners 3.35 -6.25 0 3.85 -5.75 1.20 texture: color 0.96 0.34 0.85 :end :end
Cone: start 3.60 -5.20 0 end 3.60 -5.20 0.70 radius start 0.3 end 0 texture: color 0.34 0.96 0.50 :end :end
Box: corners 3.35 -4.65 0 3.85 -4.15 0.80 texture: color 0.42 0.88 0.65 :end :end
Cone: start 3.60 -3.60 0 end 3.60 -3.60 1.30 radius start 0.3 end 0 texture: color 0.50 0.80 0.80 :end :end
Box: corners 3.35 -3.05 0 3.85 -2.55 0.40 texture: color 0.57 0.73 0.45 :end :end
Cone: start 3.60 -2.00 0 end 3.60 -2.00 0.90 radius start 0.3 end 0 texture: color 0.65 0.65 0.60 :end :end
Box: corners 3.35 -1.45 0 3.85 -0.95 1.00 texture: color 0.73 0.57 0.75 :end :end
Cone: start 3.60 -0.40 0 end 3.60 -0.40 0.50 radius start 0.3 end 0 texture: color 0.80 0.50 0.40 :end :end
Box: corners 3.35 0.15 0 3.85 0.65 0.60 texture: color 0.88 0.42 0.55 :end :end
Cone: start 3.60 1.20 0 end 3.60 1.20 1.10 radius start 0.3 end 0 texture: color 0.96 0.34 0.70 :end :end
Box: corners 3.35 1.75 0 3.85 2.25 1.20 texture: color 0.33 0.96 0.85 :end :end
Cone: start 3.60 2.80 0 end 3.60 2.80 0.70 radius start 0.3 end 0 texture: color 0.41 0.89 0.50 :end :end
Box: corners 3.35 3.35 0 3.85 3.85 0.80 texture: color 0.49 0.81 0.65 :end :end
Cone: start 3.60 4.40 0 end 3.60 4.40 1.30 radius start 0.3 end 0 texture: color 0.57 0.73 0.80 :end :end
Box: corners 3.35 4.95 0 3.85 5.45 0.40 texture: color 0.64 0.66 0.45 :end :end
Cone: start 3.60 6.00 0 end 3.60 6.00 0.90 radius start 0.3 end 0 texture: color 0.72 0.58 0.60 :end :end
Box: corners 3.35 6.55 0 3.85 7.05 1.00 texture: color 0.80 0.50 0.75 :end :end
Cone: start 3.60 7.60 0 end 3.60 7.60 0.50 radius start 0.3 end 0 texture: color 0.87 0.43 0.40 :end :end
Box: corners 3.35 8.15 0 3.85 8.65 0.60 texture: color 0.95 0.35 0.55 :end :end
Cone: start 3.60 9.20 0 end 3.60 9.20 1.10 radius start 0.3 end 0 texture: color 0.33 0.97 0.70 :end :end
Box: corners 3.35 9.75 0 3.85 10.25 1.20 texture: color 0.40 0.90 0.85 :end :end
Cone: start 3.60 10.80 0 end 3.60 10.80 0.70 radius start 0.3 end 0 texture: color 0.48 0.82 0.50 :end :end
Box: corners 3.35 11.35 0 3.85 11.85 0.80 texture: color 0.56 0.74 0.65 :end :end
Cone: start 3.60 12.40 0 end 3.60 12.40 1.30 radius start 0.3 end 0 texture: color 0.64 0.66 0.80 :end :end
Box: corners 3.35 12.95 0 3.85 13.45 0.40 texture: color 0.71 0.59 0.45 :end :end
Cone: start 3.60 14.00 0 end 3.60 14.00 0.90 radius start 0.3 end 0 texture: color 0.79 0.51 0.60 :end :end
Box: corners 3.35 14.55 0 3.85 15.05 1.00 texture: color 0.87 0.43 0.75 :end :end
Cone: start 3.60 15.60 0 end 3.60 15.60 0.50 radius start 0.3 end 0 texture: color 0.94 0.36 0.40 :end :end
Box: corners 3.35 16.15 0 3.85 16.65 0.60 texture: color 0.32 0.98 0.55 :end :end
Cone: start 3.60 17.20 0 end 3.60 17.20 1.10 radius start 0.3 end 0 texture: color 0.40 0.90 0.70 :end :end
Box: corners 3.35 17.75 0 3.85 18.25 1.20 texture: color 0.47 0.82 0.85 :end :end
Cone: start 3.60 18.80 0 end 3.60 18.80 0.70 radius start 0.3 end 0 texture: color 0.55 0.75 0.50 :end :end
Box: corners 3.35 19.35 0 3.85 19.85 0.80 texture: color 0.63 0.67 0.65 :end :end
Cone: start 3.60 20.40 0 end 3.60 20.40 1.30 radius start 0.3 end 0 texture: color 0.71 0.59 0.80 :end :end
Box: corners 3.35 20.95 0 3.85 21.45 0.40 texture: color 0.78 0.52 0.45 :end :end
Cone: start 3.60 22.00 0 end 3.60 22.00 0.90 radius start 0.3 end 0 texture: color 0.86 0.44 0.60 :end :end
Box: corners 3.35 22.55 0 3.85 23.05 1.00 texture: color 0.94 0.36 0.75 :end :end
Cone: start 3.60 23.60 0 end 3.60 23.60 0.50 radius start 0.3 end 0 texture: color 0.31 0.99 0.40 :end :end
Box: corners 3.35 24.15 0 3.85 24.65 0.60 texture: color 0.39 0.91 0.55 :end :end
Cone: start 3.60 25.20 0 end 3.60 25.20 1.10 radius start 0.3 end 0 texture: color 0.47 0.83 0.70 :end :end
Box: corners 3.35 25.75 0 3.85 26.25 1.20 texture: color 0.54 0.75 0.85 :end :end
Cone: start 3.60 26.80 0 end 3.60 26.80 0.70 radius start 0.3 end 0 texture: color 0.62 0.68 0.50 :end :end
Box: corners 3.35 27.35 0 3.85 27.85 0.80 texture: color 0.70 0.60 0.65 :end :end
Cone: start 3.60 28.40 0 end 3.60 28.40 1.30 radius start 0.3 end 0 texture: color 0.78 0.52 0.80 :end :end
Box: corners 3.35 28.95 0 3.85 29.45 0.40 texture: color 0.85 0.45 0.45 :end :end
Cone: start 3.60 30.00 0 end 3.60 30.00 0.90 radius start 0.3 end 0 texture: color 0.93 0.37 0.60 :end :end
Box: corners 3.35 30.55 0 3.85 31.05 1.00 texture: color 0.31 0.99 0.75 :end :end
Cone: start 3.60 31.60 0 end 3.60 31.60 0.50 radius start 0.3 end 0 texture: color 0.38 0.92 0.40 :end :end
Cylinder: start 4.40 -7.60 0 end 4.40 -7.60 0.40 radius 0.2 texture: color 0.37 0.93 0.40 :end :end
Sphere: centre 4.40 -6.80 0.39 radius 0.3 texture: color 0.45 0.85 0.55 :end :end
Cylinder: start 4.40 -6.00 0 end 4.40 -6.00 1.00 radius 0.2 texture: color 0.52 0.78 0.70 :end :end
Sphere: centre 4.40 -5.20 0.57 radius 0.3 texture: color 0.60 0.70 0.85 :end :end
Cylinder: start 4.40 -4.40 0 end 4.40 -4.40 0.60 radius 0.2 texture: color 0.68 0.62 0.50 :end :end
Sphere: centre 4.40 -3.60 0.45 radius 0.3 texture: color 0.75 0.54 0.65 :end :end
Cylinder: start 4.40 -2.80 0 end 4.40 -2.80 1.20 radius 0.2 texture: color 0.83 0.47 0.80 :end :end
Sphere: centre 4.40 -2.00 0.33 radius 0.3 texture: color 0.91 0.39 0.45 :end :end
Cylinder: start 4.40 -1.20 0 end 4.40 -1.20 0.80 radius 0.2 texture: color 0.99 0.31 0.60 :end :end
Sphere: centre 4.40 -0.40 0.51 radius 0.3 texture: color 0.36 0.94 0.75 :end :end
Cylinder: start 4.40 0.40 0 end 4.40 0.40 0.40 radius 0.2 texture: color 0.44 0.86 0.40 :end :end
Sphere: centre 4.40 1.20 0.39 radius 0.3 texture: color 0.52 0.78 0.55 :end :end
Cylinder: start 4.40 2.00 0 end 4.40 2.00 1.00 radius 0.2 texture: color 0.59 0.71 0.70 :end :end
Sphere: centre 4.40 2.80 0.57 radius 0.3 texture: color 0.67 0.63 0.85 :end :end
Cylinder: start 4.40 3.60 0 end 4.40 3.60 0.60 radius 0.2 texture: color 0.75 0.55 0.50 :end :end
Sphere: centre 4.40 4.40 0.45 radius 0.3 texture: color 0.82 0.47 0.65 :end :end
Cylinder: start 4.40 5.20 0 end 4.40 5.20 1.20 radius 0.2 texture: color 0.90 0.40 0.80 :end :end
Sphere: centre 4.40 6.00 0.33 radius 0.3 texture: color 0.98 0.32 0.45 :end :end
Cylinder: start 4.40 6.80 0 end 4.40 6.80 0.80 radius 0.2 texture: color 0.36 0.94 0.60 :end :end
Sphere: centre 4.40 7.60 0.51 radius 0.3 texture: color 0.43 0.87 0.75 :end :end
Cylinder: start 4.40 8.40 0 end 4.40 8.40 0.40 radius 0.2 texture: color 0.51 0.79 0.40 :end :end
Sphere: centre 4.40 9.20 0.39 radius 0.3 texture: color 0.59 0.71 0.55 :end :end
Cylinder: start 4.40 10.00 0 end 4.40 10.00 1.00 radius 0.2 texture: color 0.66 0.64 0.70 :end :end
Sphere: centre 4.40 10.80 0.57 radius 0.3 texture: color 0.74 0.56 0.85 :end :end
Cylinder: start 4.40 11.60 0 end 4.40 11.60 0.60 radius 0.2 texture: color 0.82 0.48 0.50 :end :end
Sphere: centre 4.40 12.40 0.45 radius 0.3 texture: color 0.90 0.41 0.65 :end :end
Cylinder: start 4.40 13.20 0 end 4.40 13.20 1.20 radius 0.2 texture: color 0.97 0.33 0.80 :end :end
Sphere: centre 4.40 14.00 0.33 radius 0.3 texture: color 0.35 0.95 0.45 :end :end
Cylinder: start 4.40 14.80 0 end 4.40 14.80 0.80 radius 0.2 texture: color 0.43 0.87 0.60 :end :end
Sphere: centre 4.40 15.60 0.51 radius 0.3 texture: color 0.50 0.80 0.75 :end :end
Cylinder: start 4.40 16.40 0 end 4.40 16.40 0.40 radius 0.2 texture: color 0.58 0.72 0.40 :end :end
Sphere: centre 4.40 17.20 0.39 radius 0.3 texture: color 0.66 0.64 0.55 :end :end
Cylinder: start 4.40 18.00 0 end 4.40 18.00 1.00 radius 0.2 texture: color 0.73 0.57 0.70 :end :end
Sphere: centre 4.40 18.80 0.57 radius 0.3 texture: color 0.81 0.49 0.85 :end :end
Cylinder: start 4.40 19.60 0 end 4.40 19.60 0.60 radius 0.2 texture: color 0.89 0.41 0.50 :end :end
Sphere: centre 4.40 20.40 0.45 radius 0.3 texture: color 0.96 0.34 0.65 :end :end
Cylinder: start 4.40 21.20 0 end 4.40 21.20 1.20 radius 0.2 texture: color 0.34 0.96 0.80 :end :end
Sphere: centre 4.40 22.00 0.33 radius 0.3 texture: color 0.42 0.88 0.45 :end :end
Cylinder: start 4.40 22.80 0 end 4.40 22.80 0.80 radius 0.2 texture: color 0.50 0.80 0.60 :end :end
Sphere: centre 4.40 23.60 0.51 radius 0.3 texture: color 0.57 0.73 0.75 :end :end
Cylinder: start 4.40 24.40 0 end 4.40 24.40 0.40 radius 0.2 texture: color 0.65 0.65 0.40 :end :end
Sphere: centre 4.40 25.20 0.39 radius 0.3 texture: color 0.73 0.57 0.55 :end :end
Cylinder: start 4.40 26.00 0 end 4.40 26.00 1.00 radius 0.2 texture: color 0.80 0.50 0.70 :end :end
Sphere: centre 4.40 26.80 0.57 radius 0.3 texture: color 0.88 0.42 0.85 :end :end
Cylinder: start 4.40 27.60 0 end 4.40 27.60 0.60 radius 0.2 texture: color 0.96 0.34 0.50 :end :end
Sphere: centre 4.40 28.40 0.45 radius 0.3 texture: color 0.33 0.96 0.65 :end :end
Cylinder: start 4.40 29.20 0 end 4.40 29.20 1.20 radius 0.2 texture: color 0.41 0.89 0.80 :end :end
Sphere: centre 4.40 30.00 0.33 radius 0.3 texture: color 0.49 0.81 0.45 :end :end
Cylinder: start 4.40 30.80 0 end 4.40 30.80 0.80 radius 0.2 texture: color 0.57 0.73 0.60 :end :end
Sphere: centre 4.40 31.60 0.51 radius 0.3 texture: color 0.64 0.66 0.75 :end :end
Cone: start 5.20 -7.60 0 end 5.20 -7.60 1.20 radius start 0.3 end 0 texture: color 0.63 0.67 0.75 :end :end
Box: corners 4.95 -7.05 0 5.45 -6.55 0.30 texture: color 0.71 0.59 0.40 :end :end
Cone: start 5.20 -6.00 0 end 5.20 -6.00 0.80 radius start 0.3 end 0 texture: color 0.78 0.52 0.55 :end :end
Box: corners 4.95 -5.45 0 5.45 -4.95 0.90 texture: color 0.86 0.44 0.70 :end :end
Cone: start 5.20 -4.40 0 end 5.20 -4.40 1.40 radius start 0.3 end 0 texture: color 0.94 0.36 0.85 :end :end
Box: corners 4.95 -3.85 0 5.45 -3.35 0.50 texture: color 0.31 0.99 0.50 :end :end
Cone: start 5.20 -2.80 0 end 5.20 -2.80 1.00 radius start 0.3 end 0 texture: color 0.39 0.91 0.65 :end :end
Box: corners 4.95 -2.25 0 5.45 -1.75 1.10 texture: color 0.47 0.83 0.80 :end :end
Cone: start 5.20 -1.20 0 end 5.20 -1.20 0.60 radius start 0.3 end 0 texture: color 0.54 0.75 0.45 :end :end
Box: corners 4.95 -0.65 0 5.45 -0.15 0.70 texture: color 0.62 0.68 0.60 :end :end
Cone: start 5.20 0.40 0 end 5.20 0.40 1.20 radius start 0.3 end 0 texture: color 0.70 0.60 0.75 :end :end
Box: corners 4.95 0.95 0 5.45 1.45 0.30 texture: color 0.78 0.52 0.40 :end :end
Cone: start 5.20 2.00 0 end 5.20 2.00 0.80 radius start 0.3 end 0 texture: color 0.85 0.45 0.55 :end :end
Box: corners 4.95 2.55 0 5.45 3.05 0.90 texture: color 0.93 0.37 0.70 :end :end
Cone: start 5.20 3.60 0 end 5.20 3.60 1.40 radius start 0.3 end 0 texture: color 0.31 0.99 0.85 :end :end
Box: corners 4.95 4.15 0 5.45 4.65 0.50 texture: color 0.38 0.92 0.50 :end :end
Cone: start 5.20 5.20 0 end 5.20 5.20 1.00 radius start 0.3 end 0 texture: color 0.46 0.84 0.65 :end :end
Box: corners 4.95 5.75 0 5.45 6.25 1.10 texture: color 0.54 0.76 0.80 :end :end
Cone: start 5.20 6.80 0 end 5.20 6.80 0.60 radius start 0.3 end 0 texture: color 0.61 0.69 0.45 :end :end
Box: corners 4.95 7.35 0 5.45 7.85 0.70 texture: color 0.69 0.61 0.60 :end :end
Cone: start 5.20 8.40 0 end 5.20 8.40 1.20 radius start 0.3 end 0 texture: color 0.77 0.53 0.75 :end :end
Box: corners 4.95 8.95 0 5.45 9.45 0.30 texture: color 0.85 0.45 0.40 :end :end
Cone: start 5.20 10.00 0 end 5.20 10.00 0.80 radius start 0.3 end 0 texture: color 0.92 0.38 0.55 :end :end
Box: corners 4.95 10.55 0 5.45 11.05 0.90 texture: color 0.30 1.00 0.70 :end :end
Cone: start 5.20 11.60 0 end 5.20 11.60 1.40 radius start 0.3 end 0 texture: color 0.38 0.92 0.85 :end :end
Box: corners 4.95 12.15 0 5.45 12.65 0.50 texture: color 0.45 0.85 0.50 :end :end
Cone: start 5.20 13.20 0 end 5.20 13.20 1.00 radius start 0.3 end 0 texture: color 0.53 0.77 0.65 :end :end
Box: corners 4.95 13.75 0 5.45 14.25 1.10 texture: color 0.61 0.69 0.80 :end :end
Cone: start 5.20 14.80 0 end 5.20 14.80 0.60 radius start 0.3 end 0 texture: color 0.69 0.61 0.45 :end :end
Box: corners 4.95 15.35 0 5.45 15.85 0.70 texture: color 0.76 0.54 0.60 :end :end
Cone: start 5.20 16.40 0 end 5.20 16.40 1.20 radius start 0.3 end 0 texture: color 0.84 0.46 0.75 :end :end
Box: corners 4.95 16.95 0 5.45 17.45 0.30 texture: color 0.92 0.38 0.40 :end :end
Cone: start 5.20 18.00 0 end 5.20 18.00 0.80 radius start 0.3 end 0 texture: color 0.99 0.31 0.55 :end :end
Box: corners 4.95 18.55 0 5.45 19.05 0.90 texture: color 0.37 0.93 0.70 :end :end
Cone: start 5.20 19.60 0 end 5.20 19.60 1.40 radius start 0.3 end 0 texture: color 0.45 0.85 0.85 :end :end
Box: corners 4.95 20.15 0 5.45 20.65 0.50 texture: color 0.52 0.78 0.50 :end :end
Cone: start 5.20 21.20 0 end 5.20 21.20 1.00 radius start 0.3 end 0 texture: color 0.60 0.70 0.65 :end :end
Box: corners 4.95 21.75 0 5.45 22.25 1.10 texture: color 0.68 0.62 0.80 :end :end
Cone: start 5.20 22.80 0 end 5.20 22.80 0.60 radius start 0.3 end 0 texture: color 0.75 0.54 0.45 :end :end
Box: corners 4.95 23.35 0 5.45 23.85 0.70 texture: color 0.83 0.47 0.60 :end :end
Cone: start 5.20 24.40 0 end 5.20 24.40 1.20 radius start 0.3 end 0 texture: color 0.91 0.39 0.75 :end :end
Box: corners 4.95 24.95 0 5.45 25.45 0.30 texture: color 0.99 0.31 0.40 :end :end
Cone: start 5.20 26.00 0 end 5.20 26.00 0.80 radius start 0.3 end 0 texture: color 0.36 0.94 0.55 :end :end
Box: corners 4.95 26.55 0 5.45 27.05 0.90 texture: color 0.44 0.86 0.70 :end :end
Cone: start 5.20 27.60 0 end 5.20 27.60 1.40 radius start 0.3 end 0 texture: color 0.52 0.78 0.85 :end :end
Box: corners 4.95 28.15 0 5.45 28.65 0.50 texture: color 0.59 0.71 0.50 :end :end
Cone: start 5.20 29.20 0 end 5.20 29.20 1.00 radius start 0.3 end 0 texture: color 0.67 0.63 0.65 :end :end
Box: corners 4.95 29.75 0 5.45 30.25 1.10 texture: color 0.75 0.55 0.80 :end :end
Cone: start 5.20 30.80 0 end 5.20 30.80 0.60 radius start 0.3 end 0 texture: color 0.82 0.47 0.45 :end :end
Box: corners 4.95 31.35 0 5.45 31.85 0.70 texture: color 0.90 0.40 0.60 :end :end
Sphere: centre 6.00 -7.60 0.42 radius 0.3 texture: color 0.89 0.41 0.60 :end :end
Cylinder: start 6.00 -6.80 0 end 6.00 -6.80 1.10 radius 0.2 texture: color 0.96 0.34 0.75 :end :end
Sphere: centre 6.00 -6.00 0.30 radius 0.3 texture: color 0.34 0.96 0.40 :end :end
Cylinder: start 6.00 -5.20 0 end 6.00 -5.20 0.70 radius 0.2 texture: color 0.42 0.88 0.55 :end :end
Sphere: centre 6.00 -4.40 0.48 radius 0.3 texture: color 0.50 0.80 0.70 :end :end
Cylinder: start 6.00 -3.60 0 end 6.00 -3.60 1.30 radius 0.2 texture: color 0.57 0.73 0.85 :end :end
Sphere: centre 6.00 -2.80 0.36 radius 0.3 texture: color 0.65 0.65 0.50 :end :end
Cylinder: start 6.00 -2.00 0 end 6.00 -2.00 0.90 radius 0.2 texture: color 0.73 0.57 0.65 :end :end
Sphere: centre 6.00 -1.20 0.54 radius 0.3 texture: color 0.80 0.50 0.80 :end :end
Cylinder: start 6.00 -0.40 0 end 6.00 -0.40 0.50 radius 0.2 texture: color 0.88 0.42 0.45 :end :end
Sphere: centre 6.00 0.40 0.42 radius 0.3 texture: color 0.96 0.34 0.60 :end :end
Cylinder: start 6.00 1.20 0 end 6.00 1.20 1.10 radius 0.2 texture: color 0.33 0.96 0.75 :end :end
Sphere: centre 6.00 2.00 0.30 radius 0.3 texture: color 0.41 0.89 0.40 :end :end
Cylinder: start 6.00 2.80 0 end 6.00 2.80 0.70 radius 0.2 texture: color 0.49 0.81 0.55 :end :end
Sphere: centre 6.00 3.60 0.48 radius 0.3 texture: color 0.57 0.73 0.70 :end :end
Cylinder: start 6.00 4.40 0 end 6.00 4.40 1.30 radius 0.2 texture: color 0.64 0.66 0.85 :end :end
Sphere: centre 6.00 5.20 0.36 radius 0.3 texture: color 0.72 0.58 0.50 :end :end
Cylinder: start 6.00 6.00 0 end 6.00 6.00 0.90 radius 0.2 texture: color 0.80 0.50 0.65 :end :end
Sphere: centre 6.00 6.80 0.54 radius 0.3 texture: color 0.87 0.43 0.80 :end :end
Cylinder: start 6.00 7.60 0 end 6.00 7.60 0.50 radius 0.2 texture: color 0.95 0.35 0.45 :end :end
Sphere: centre 6.00 8.40 0.42 radius 0.3 texture: color 0.33 0.97 0.60 :end :end
Cylinder: start 6.00 9.20 0 end 6.00 9.20 1.10 radius 0.2 texture: color 0.40 0.90 0.75 :end :end
Sphere: centre 6.00 10.00 0.30 radius 0.3 texture: color 0.48 0.82 0.40 :end :end
Cylinder: start 6.00 10.80 0 end 6.00 10.80 0.70 radius 0.2 texture: color 0.56 0.74 0.55 :end :end
Sphere: centre 6.00 11.60 0.48 radius 0.3 texture: color 0.64 0.66 0.70 :end :end
Cylinder: start 6.00 12.40 0 end 6.00 12.40 1.30 radius 0.2 texture: color 0.71 0.59 0.85 :end :end
Sphere: centre 6.00 13.20 0.36 radius 0.3 texture: color 0.79 0.51 0.50 :end :end
Cylinder: start 6.00 14.00 0 end 6.00 14.00 0.90 radius 0.2 texture: color 0.87 0.43 0.65 :end :end
Sphere: centre 6.00 14.80 0.54 radius 0.3 texture: color 0.94 0.36 0.80 :end :end
Cylinder: start 6.00 15.60 0 end 6.00 15.60 0.50 radius 0.2 texture: color 0.32 0.98 0.45 :end :end
Sphere: centre 6.00 16.40 0.42 radius 0.3 texture: color 0.40 0.90 0.60 :end :end
Cylinder: start 6.00 17.20 0 end 6.00 17.20 1.10 radius 0.2 texture: color 0.47 0.82 0.75 :end :end
Sphere: centre 6.00 18.00 0.30 radius 0.3 texture: color 0.55 0.75 0.40 :end :end
Cylinder: start 6.00 18.80 0 end 6.00 18.80 0.70 radius 0.2 texture: color 0.63 0.67 0.55 :end :end
Sphere: centre 6.00 19.60 0.48 radius 0.3 texture: color 0.71 0.59 0.70 :end :end
Cylinder: start 6.00 20.40 0 end 6.00 20.40 1.30 radius 0.2 texture: color 0.78 0.52 0.85 :end :end
Sphere: centre 6.00 21.20 0.36 radius 0.3 texture: color 0.86 0.44 0.50 :end :end
Cylinder: start 6.00 22.00 0 end 6.00 22.00 0.90 radius 0.2 texture: color 0.94 0.36 0.65 :end :end
Sphere: centre 6.00 22.80 0.54 radius 0.3 texture: color 0.31 0.99 0.80 :end :end
Cylinder: start 6.00 23.60 0 end 6.00 23.60 0.50 radius 0.2 texture: color 0.39 0.91 0.45 :end :end
Sphere: centre 6.00 24.40 0.42 radius 0.3 texture: color 0.47 0.83 0.60 :end :end
Cylinder: start 6.00 25.20 0 end 6.00 25.20 1.10 radius 0.2 texture: color 0.54 0.75 0.75 :end :end
Sphere: centre 6.00 26.00 0.30 radius 0.3 texture: color 0.62 0.68 0.40 :end :end
Cylinder: start 6.00 26.80 0 end 6.00 26.80 0.70 radius 0.2 texture: color 0.70 0.60 0.55 :end :end
Sphere: centre 6.00 27.60 0.48 radius 0.3 texture: color 0.78 0.52 0.70 :end :end
Cylinder: start 6.00 28.40 0 end 6.00 28.40 1.30 radius 0.2 texture: color 0.85 0.45 0.85 :end :end
Sphere: centre 6.00 29.20 0.36 radius 0.3 texture: color 0.93 0.37 0.50 :end :end
Cylinder: start 6.00 30.00 0 end 6.00 30.00 0.90 radius 0.2 texture: color 0.31 0.99 0.65 :end :end
Sphere: centre 6.00 30.80 0.54 radius 0.3 texture: color 0.38 0.92 0.80 :end :end
Cylinder: start 6.00 31.60 0 end 6.00 31.60 0.50 radius 0.2 texture: color 0.46 0.84 0.45 :end :end
Box: corners 6.55 -7.85 0 7.05 -7.35 0.40 texture: color 0.45 0.85 0.45 :end :end
Cone: start 6.80 -6.80 0 end 6.80 -6.80 0.90 radius start 0.3 end 0 texture: color 0.52 0.78 0.60 :end :end
Box: corners 6.55 -6.25 0 7.05 -5.75 1.00 texture: color 0.60 0.70 0.75 :end :end
Cone: start 6.80 -5.20 0 end 6.80 -5.20 0.50 radius start 0.3 end 0 texture: color 0.68 0.62 0.40 :end :end
Box: corners 6.55 -4.65 0 7.05 -4.15 0.60 texture: color 0.75 0.54 0.55 :end :end
Cone: start 6.80 -3.60 0 end 6.80 -3.60 1.10 radius start 0.3 end 0 texture: color 0.83 0.47 0.70 :end :end
Box: corners 6.55 -3.05 0 7.05 -2.55 1.20 texture: color 0.91 0.39 0.85 :end :end
Cone: start 6.80 -2.00 0 end 6.80 -2.00 0.70 radius start 0.3 end 0 texture: color 0.99 0.31 0.50 :end :end
Box: corners 6.55 -1.45 0 7.05 -0.95 0.80 texture: color 0.36 0.94 0.65 :end :end
Cone: start 6.80 -0.40 0 end 6.80 -0.40 1.30 radius start 0.3 end 0 texture: color 0.44 0.86 0.80 :end :end
Box: corners 6.55 0.15 0 7.05 0.65 0.40 texture: color 0.52 0.78 0.45 :end :end
Cone: start 6.80 1.20 0 end 6.80 1.20 0.90 radius start 0.3 end 0 texture: color 0.59 0.71 0.60 :end :end
Box: corners 6.55 1.75 0 7.05 2.25 1.00 texture: color 0.67 0.63 0.75 :end :end
Cone: start 6.80 2.80 0 end 6.80 2.80 0.50 radius start 0.3 end 0 texture: color 0.75 0.55 0.40 :end :end
Box: corners 6.55 3.35 0 7.05 3.85 0.60 texture: color 0.82 0.47 0.55 :end :end
Cone: start 6.80 4.40 0 end 6.80 4.40 1.10 radius start 0.3 end 0 texture: color 0.90 0.40 0.70 :end :end
Box: corners 6.55 4.95 0 7.05 5.45 1.20 texture: color 0.98 0.32 0.85 :end :end
Cone: start 6.80 6.00 0 end 6.80 6.00 0.70 radius start 0.3 end 0 texture: color 0.36 0.94 0.50 :end :end
Box: corners 6.55 6.55 0 7.05 7.05 0.80 texture: color 0.43 0.87 0.65 :end :end
Cone: start 6.80 7.60 0 end 6.80 7.60 1.30 radius start 0.3 end 0 texture: color 0.51 0.79 0.80 :end :end
Box: corners 6.55 8.15 0 7.05 8.65 0.40 texture: color 0.59 0.71 0.45 :end :end
Cone: start 6.80 9.20 0 end 6.80 9.20 0.90 radius start 0.3 end 0 texture: color 0.66 0.64 0.60 :end :end
Box: corners 6.55 9.75 0 7.05 10.25 1.00 texture: color 0.74 0.56 0.75 :end :end
Cone: start 6.80 10.80 0 end 6.80 10.80 0.50 radius start 0.3 end 0 texture: color 0.82 0.48 0.40 :end :end
Box: corners 6.55 11.35 0 7.05 11.85 0.60 texture: color 0.90 0.41 0.55 :end :end
Cone: start 6.80 12.40 0 end 6.80 12.40 1.10 radius start 0.3 end 0 texture: color 0.97 0.33 0.70 :end :end
Box: corners 6.55 12.95 0 7.05 13.45 1.20 texture: color 0.35 0.95 0.85 :end :end
Cone: start 6.80 14.00 0 end 6.80 14.00 0.70 radius start 0.3 end 0 texture: color 0.43 0.87 0.50 :end :end
Box: corners 6.55 14.55 0 7.05 15.05 0.80 texture: color 0.50 0.80 0.65 :end :end
Cone: start 6.80 15.60 0 end 6.80 15.60 1.30 radius start 0.3 end 0 texture: color 0.58 0.72 0.80 :end :end
Box: corners 6.55 16.15 0 7.05 16.65 0.40 texture: color 0.66 0.64 0.45 :end :end
Cone: start 6.80 17.20 0 end 6.80 17.20 0.90 radius start 0.3 end 0 texture: color 0.73 0.57 0.60 :end :end
Box: corners 6.55 17.75 0 7.05 18.25 1.00 texture: color 0.81 0.49 0.75 :end :end
Cone: start 6.80 18.80 0 end 6.80 18.80 0.50 radius start 0.3 end 0 texture: color 0.89 0.41 0.40 :end :end
Box: corners 6.55 19.35 0 7.05 19.85 0.60 texture: color 0.96 0.34 0.55 :end :end
Cone: start 6.80 20.40 0 end 6.80 20.40 1.10 radius start 0.3 end 0 texture: color 0.34 0.96 0.70 :end :end
Box: corners 6.55 20.95 0 7.05 21.45 1.20 texture: color 0.42 0.88 0.85 :end :end
Cone: start 6.80 22.00 0 end 6.80 22.00 0.70 radius start 0.3 end 0 texture: color 0.50 0.80 0.50 :end :end
Box: corners 6.55 22.55 0 7.05 23.05 0.80 texture: color 0.57 0.73 0.65 :end :end
Cone: start 6.80 23.60 0 end 6.80 23.60 1.30 radius start 0.3 end 0 texture: color 0.65 0.65 0.80 :end :end
Box: corners 6.55 24.15 0 7.05 24.65 0.40 texture: color 0.73 0.57 0.45 :end :end
Cone: start 6.80 25.20 0 end 6.80 25.20 0.90 radius start 0.3 end 0 texture: color 0.80 0.50 0.60 :end :end
Box: corners 6.55 25.75 0 7.05 26.25 1.00 texture: color 0.88 0.42 0.75 :end :end
Cone: start 6.80 26.80 0 end 6.80 26.80 0.50 radius start 0.3 end 0 texture: color 0.96 0.34 0.40 :end :end
Box: corners 6.55 27.35 0 7.05 27.85 0.60 texture: color 0.33 0.96 0.55 :end :end
Cone: start 6.80 28.40 0 end 6.80 28.40 1.10 radius start 0.3 end 0 texture: color 0.41 0.89 0.70 :end :end
Box: corners 6.55 28.95 0 7.05 29.45 1.20 texture: color 0.49 0.81 0.85 :end :end
Cone: start 6.80 30.00 0 end 6.80 30.00 0.70 radius start 0.3 end 0 texture: color 0.57 0.73 0.50 :end :end
Box: corners 6.55 30.55 0 7.05 31.05 0.80 texture: color 0.64 0.66 0.65 :end :end
Cone: start 6.80 31.60 0 end 6.80 31.60 1.30 radius start 0.3 end 0 texture: color 0.72 0.58 0.80 :end :end
Cylinder: start 7.60 -7.60 0 end 7.60 -7.60 1.20 radius 0.2 texture: color 0.71 0.59 0.80 :end :end
Sphere: centre 7.60 -6.80 0.33 radius 0.3 texture: color 0.78 0.52 0.45 :end :end
Cylinder: start 7.60 -6.00 0 end 7.60 -6.00 0.80 radius 0.2 texture: color 0.86 0.44 0.60 :end :end
Sphere: centre 7.60 -5.20 0.51 radius 0.3 texture: color 0.94 0.36 0.75 :end :end
Cylinder: start 7.60 -4.40 0 end 7.60 -4.40 0.40 radius 0.2 texture: color 0.31 0.99 0.40 :end :end
Sphere: centre 7.60 -3.60 0.39 radius 0.3 texture: color 0.39 0.91 0.55 :end :end
Cylinder: start 7.60 -2.80 0 end 7.60 -2.80 1.00 radius 0.2 texture: color 0.47 0.83 0.70 :end :end
Sphere: centre 7.60 -2.00 0.57 radius 0.3 texture: color 0.54 0.75 0.85 :end :end
Cylinder: start 7.60 -1.20 0 end 7.60 -1.20 0.60 radius 0.2 texture: color 0.62 0.68 0.50 :end :end
Sphere: centre 7.60 -0.40 0.45 radius 0.3 texture: color 0.70 0.60 0.65 :end :end
Cylinder: start 7.60 0.40 0 end 7.60 0.40 1.20 radius 0.2 texture: color 0.78 0.52 0.80 :end :end
Sphere: centre 7.60 1.20 0.33 radius 0.3 texture: color 0.85 0.45 0.45 :end :end
Cylinder: start 7.60 2.00 0 end 7.60 2.00 0.80 radius 0.2 texture: color 0.93 0.37 0.60 :end :end
Sphere: centre 7.60 2.80 0.51 radius 0.3 texture: color 0.31 0.99 0.75 :end :end
Cylinder: start 7.60 3.60 0 end 7.60 3.60 0.40 radius 0.2 texture: color 0.38 0.92 0.40 :end :end
Sphere: centre 7.60 4.40 0.39 radius 0.3 texture: color 0.46 0.84 0.55 :end :end
Cylinder: start 7.60 5.20 0 end 7.60 5.20 1.00 radius 0.2 texture: color 0.54 0.76 0.70 :end :end
Sphere: centre 7.60 6.00 0.57 radius 0.3 texture: color 0.61 0.69 0.85 :end :end
Cylinder: start 7.60 6.80 0 end 7.60 6.80 0.60 radius 0.2 texture: color 0.69 0.61 0.50 :end :end
Sphere: centre 7.60 7.60 0.45 radius 0.3 texture: color 0.77 0.53 0.65 :end :end
Cylinder: start 7.60 8.40 0 end 7.60 8.40 1.20 radius 0.2 texture: color 0.85 0.45 0.80 :end :end
Sphere: centre 7.60 9.20 0.33 radius 0.3 texture: color 0.92 0.38 0.45 :end :end
Cylinder: start 7.60 10.00 0 end 7.60 10.00 0.80 radius 0.2 texture: color 0.30 1.00 0.60 :end :end
Sphere: centre 7.60 10.80 0.51 radius 0.3 texture: color 0.38 0.92 0.75 :end :end
Cylinder: start 7.60 11.60 0 end 7.60 11.60 0.40 radius 0.2 texture: color 0.45 0.85 0.40 :end :end
Sphere: centre 7.60 12.40 0.39 radius 0.3 texture: color 0.53 0.77 0.55 :end :end
Cylinder: start 7.60 13.20 0 end 7.60 13.20 1.00 radius 0.2 texture: color 0.61 0.69 0.70 :end :end
Sphere: centre 7.60 14.00 0.57 radius 0.3 texture: color 0.69 0.61 0.85 :end :end
Cylinder: start 7.60 14.80 0 end 7.60 14.80 0.60 radius 0.2 texture: color 0.76 0.54 0.50 :end :end
Sphere: centre 7.60 15.60 0.45 radius 0.3 texture: color 0.84 0.46 0.65 :end :end
Cylinder: start 7.60 16.40 0 end 7.60 16.40 1.20 radius 0.2 texture: color 0.92 0.38 0.80 :end :end
Sphere: centre 7.60 17.20 0.33 radius 0.3 texture: color 0.99 0.31 0.45 :end :end
Cylinder: start 7.60 18.00 0 end 7.60 18.00 0.80 radius 0.2 texture: color 0.37 0.93 0.60 :end :end
Sphere: centre 7.60 18.80 0.51 radius 0.3 texture: color 0.45 0.85 0.75 :end :end
Cylinder: start 7.60 19.60 0 end 7.60 19.60 0.40 radius 0.2 texture: color 0.52 0.78 0.40 :end :end
Sphere: centre 7.60 20.40 0.39 radius 0.3 texture: color 0.60 0.70 0.55 :end :end
Cylinder: start 7.60 21.20 0 end 7.60 21.20 1.00 radius 0.2 texture: color 0.68 0.62 0.70 :end :end
Sphere: centre 7.60 22.00 0.57 radius 0.3 texture: color 0.75 0.54 0.85 :end :end
Cylinder: start 7.60 22.80 0 end 7.60 22.80 0.60 radius 0.2 texture: color 0.83 0.47 0.50 :end :end
Sphere: centre 7.60 23.60 0.45 radius 0.3 texture: color 0.91 0.39 0.65 :end :end
Cylinder: start 7.60 24.40 0 end 7.60 24.40 1.20 radius 0.2 texture: color 0.99 0.31 0.80 :end :end
Sphere: centre 7.60 25.20 0.33 radius 0.3 texture: color 0.36 0.94 0.45 :end :end
Cylinder: start 7.60 26.00 0 end 7.60 26.00 0.80 radius 0.2 texture: color 0.44 0.86 0.60 :end :end
Sphere: centre 7.60 26.80 0.51 radius 0.3 texture: color 0.52 0.78 0.75 :end :end
Cylinder: start 7.60 27.60 0 end 7.60 27.60 0.40 radius 0.2 texture: color 0.59 0.71 0.40 :end :end
Sphere: centre 7.60 28.40 0.39 radius 0.3 texture: color 0.67 0.63 0.55 :end :end
Cylinder: start 7.60 29.20 0 end 7.60 29.20 1.00 radius 0.2 texture: color 0.75 0.55 0.70 :end :end
Sphere: centre 7.60 30.00 0.57 radius 0.3 texture: color 0.82 0.47 0.85 :end :end
Cylinder: start 7.60 30.80 0 end 7.60 30.80 0.60 radius 0.2 texture: color 0.90 0.40 0.50 :end :end
Sphere: centre 7.60 31.60 0.45 radius 0.3 texture: color 0.98 0.32 0.65 :end :end
Cone: start 8.40 -7.60 0 end 8.40 -7.60 1.00 radius start 0.3 end 0 texture: color 0.96 0.34 0.65 :end :end
Box: corners 8.15 -7.05 0 8.65 -6.55 1.10 texture: color 0.34 0.96 0.80 :end :end
Cone: start 8.40 -6.00 0 end 8.40 -6.00 0.60 radius start 0.3 end 0 texture: color 0.42 0.88 0.45 :end :end
Box: corners 8.15 -5.45 0 8.65 -4.95 0.70 texture: color 0.50 0.80 0.60 :end :end
Cone: start 8.40 -4.40 0 end 8.40 -4.40 1.20 radius start 0.3 end 0 texture: color 0.57 0.73 0.75 :end :end
Box: corners 8.15 -3.85 0 8.65 -3.35 0.30 texture: color 0.65 0.65 0.40 :end :end
Cone: start 8.40 -2.80 0 end 8.40 -2.80 0.80 radius start 0.3 end 0 texture: color 0.73 0.57 0.55 :end :end
Box: corners 8.15 -2.25 0 8.65 -1.75 0.90 texture: color 0.80 0.50 0.70 :end :end
Cone: start 8.40 -1.20 0 end 8.40 -1.20 1.40 radius start 0.3 end 0 texture: color 0.88 0.42 0.85 :end :end
Box: corners 8.15 -0.65 0 8.65 -0.15 0.50 texture: color 0.96 0.34 0.50 :end :end
Cone: start 8.40 0.40 0 end 8.40 0.40 1.00 radius start 0.3 end 0 texture: color 0.33 0.96 0.65 :end :end
Box: corners 8.15 0.95 0 8.65 1.45 1.10 texture: color 0.41 0.89 0.80 :end :end
Cone: start 8.40 2.00 0 end 8.40 2.00 0.60 radius start 0.3 end 0 texture: color 0.49 0.81 0.45 :end :end
Box: corners 8.15 2.55 0 8.65 3.05 0.70 texture: color 0.57 0.73 0.60 :end :end
Cone: start 8.40 3.60 0 end 8.40 3.60 1.20 radius start 0.3 end 0 texture: color 0.64 0.66 0.75 :end :end
Box: corners 8.15 4.15 0 8.65 4.65 0.30 texture: color 0.72 0.58 0.40 :end :end
Cone: start 8.40 5.20 0 end 8.40 5.20 0.80 radius start 0.3 end 0 texture: color 0.80 0.50 0.55 :end :end
Box: corners 8.15 5.75 0 8.65 6.25 0.90 texture: color 0.87 0.43 0.70 :end :end
Cone: start 8.40 6.80 0 end 8.40 6.80 1.40 radius start 0.3 end 0 texture: color 0.95 0.35 0.85 :end :end
Box: corners 8.15 7.35 0 8.65 7.85 0.50 texture: color 0.33 0.97 0.50 :end :end
Cone: start 8.40 8.40 0 end 8.40 8.40 1.00 radius start 0.3 end 0 texture: color 0.40 0.90 0.65 :end :end
Box: corners 8.15 8.95 0 8.65 9.45 1.10 texture: color 0.48 0.82 0.80 :end :end
Cone: start 8.40 10.00 0 end 8.40 10.00 0.60 radius start 0.3 end 0 texture: color 0.56 0.74 0.45 :end :end
Box: corners 8.15 10.55 0 8.65 11.05 0.70 texture: color 0.64 0.66 0.60 :end :end
Cone: start 8.40 11.60 0 end 8.40 11.60 1.20 radius start 0.3 end 0 texture: color 0.71 0.59 0.75 :end :end
Box: corners 8.15 12.15 0 8.65 12.65 0.30 texture: color 0.79 0.51 0.40 :end :end
Cone: start 8.40 13.20 0 end 8.40 13.20 0.80 radius start 0.3 end 0 texture: color 0.87 0.43 0.55 :end :end
Box: corners 8.15 13.75 0 8.65 14.25 0.90 texture: color 0.94 0.36 0.70 :end :end
Cone: start 8.40 14.80 0 end 8.40 14.80 1.40 radius start 0.3 end 0 texture: color 0.32 0.98 0.85 :end :end
Box: corners 8.15 15.35 0 8.65 15.85 0.50 texture: color 0.40 0.90 0.50 :end :end
Cone: start 8.40 16.40 0 end 8.40 16.40 1.00 radius start 0.3 end 0 texture: color 0.47 0.82 0.65 :end :end
Box: corners 8.15 16.95 0 8.65 17.45 1.10 texture: color 0.55 0.75 0.80 :end :end
Cone: start 8.40 18.00 0 end 8.40 18.00 0.60 radius start 0.3 end 0 texture: color 0.63 0.67 0.45 :end :end
Box: corners 8.15 18.55 0 8.65 19.05 0.70 texture: color 0.71 0.59 0.60 :end :end
Cone: start 8.40 19.60 0 end 8.40 19.60 1.20 radius start 0.3 end 0 texture: color 0.78 0.52 0.75 :end :end
Box: corners 8.15 20.15 0 8.65 20.65 0.30 texture: color 0.86 0.44 0.40 :end :end
Cone: start 8.40 21.20 0 end 8.40 21.20 0.80 radius start 0.3 end 0 texture: color 0.94 0.36 0.55 :end :end
Box: corners 8.15 21.75 0 8.65 22.25 0.90 texture: color 0.31 0.99 0.70 :end :end
Cone: start 8.40 22.80 0 end 8.40 22.80 1.40 radius start 0.3 end 0 texture: color 0.39 0.91 0.85 :end :end
Box: corners 8.15 23.35 0 8.65 23.85 0.50 texture: color 0.47 0.83 0.50 :end :end
Cone: start 8.40 24.40 0 end 8.40 24.40 1.00 radius start 0.3 end 0 texture: color 0.54 0.75 0.65 :end :end
Box: corners 8.15 24.95 0 8.65 25.45 1.10 texture: color 0.62 0.68 0.80 :end :end
Cone: start 8.40 26.00 0 end 8.40 26.00 0.60 radius start 0.3 end 0 texture: color 0.70 0.60 0.45 :end :end
Box: corners 8.15 26.55 0 8.65 27.05 0.70 texture: color 0.78 0.52 0.60 :end :end
Cone: start 8.40 27.60 0 end 8.40 27.60 1.20 radius start 0.3 end 0 texture: color 0.85 0.45 0.75 :end :end
Box: corners 8.15 28.15 0 8.65 28.65 0.30 texture: color 0.93 0.37 0.40 :end :end
Cone: start 8.40 29.20 0 end 8.40 29.20 0.80 radius start 0.3 end 0 texture: color 0.31 0.99 0.55 :end :end
Box: corners 8.15 29.75 0 8.65 30.25 0.90 texture: color 0.38 0.92 0.70 :end :end
Cone: start 8.40 30.80 0 end 8.40 30.80 1.40 radius start 0.3 end 0 texture: color 0.46 0.84 0.85 :end :end
Box: corners 8.15 31.35 0 8.65 31.85 0.50 texture: color 0.54 0.76 0.50 :end :end
Sphere: centre 9.20 -7.60 0.36 radius 0.3 texture: color 0.52 0.78 0.50 :end :end
Cylinder: start 9.20 -6.80 0 end 9.20 -6.80 0.90 radius 0.2 texture: color 0.60 0.70 0.65 :end :end
Sphere: centre 9.20 -6.00 0.54 radius 0.3 texture: color 0.68 0.62 0.80 :end :end
Cylinder: start 9.20 -5.20 0 end 9.20 -5.20 0.50 radius 0.2 texture: color 0.75 0.54 0.45 :end :end
Sphere: centre 9.20 -4.40 0.42 radius 0.3 texture: color 0.83 0.47 0.60 :end :end
Cylinder: start 9.20 -3.60 0 end 9.20 -3.60 1.10 radius 0.2 texture: color 0.91 0.39 0.75 :end :end
Sphere: centre 9.20 -2.80 0.30 radius 0.3 texture: color 0.99 0.31 0.40 :end :end
Cylinder: start 9.20 -2.00 0 end 9.20 -2.00 0.70 radius 0.2 texture: color 0.36 0.94 0.55 :end :end
Sphere: centre 9.20 -1.20 0.48 radius 0.3 texture: color 0.44 0.86 0.70 :end :end
Cylinder: start 9.20 -0.40 0 end 9.20 -0.40 1.30 radius 0.2 texture: color 0.52 0.78 0.85 :end :end
Sphere: centre 9.20 0.40 0.36 radius 0.3 texture: color 0.59 0.71 0.50 :end :end
Cylinder: start 9.20 1.20 0 end 9.20 1.20 0.90 radius 0.2 texture: color 0.67 0.63 0.65 :end :end
Sphere: centre 9.20 2.00 0.54 radius 0.3 texture: color 0.75 0.55 0.80 :end :end
Cylinder: start 9.20 2.80 0 end 9.20 2.80 0.50 radius 0.2 texture: color 0.82 0.47 0.45 :end :end
Sphere: centre 9.20 3.60 0.42 radius 0.3 texture: color 0.90 0.40 0.60 :end :end
Cylinder: start 9.20 4.40 0 end 9.20 4.40 1.10 radius 0.2 texture: color 0.98 0.32 0.75 :end :end
Sphere: centre 9.20 5.20 0.30 radius 0.3 texture: color 0.36 0.94 0.40 :end :end
Cylinder: start 9.20 6.00 0 end 9.20 6.00 0.70 radius 0.2 texture: color 0.43 0.87 0.55 :end :end
Sphere: centre 9.20 6.80 0.48 radius 0.3 texture: color 0.51 0.79 0.70 :end :end
Cylinder: start 9.20 7.60 0 end 9.20 7.60 1.30 radius 0.2 texture: color 0.59 0.71 0.85 :end :end
Sphere: centre 9.20 8.40 0.36 radius 0.3 texture: color 0.66 0.64 0.50 :end :end
Cylinder: start 9.20 9.20 0 end 9.20 9.20 0.90 radius 0.2 texture: color 0.74 0.56 0.65 :end :end
Sphere: centre 9.20 10.00 0.54 radius 0.3 texture: color 0.82 0.48 0.80 :end :end
Cylinder: start 9.20 10.80 0 end 9.20 10.80 0.50 radius 0.2 texture: color 0.90 0.41 0.45 :end :end
Sphere: centre 9.20 11.60 0.42 radius 0.3 texture: color 0.97 0.33 0.60 :end :end
Cylinder: start 9.20 12.40 0 end 9.20 12.40 1.10 radius 0.2 texture: color 0.35 0.95 0.75 :end :end
Sphere: centre 9.20 13.20 0.30 radius 0.3 texture: color 0.43 0.87 0.40 :end :end
Cylinder: start 9.20 14.00 0 end 9.20 14.00 0.70 radius 0.2 texture: color 0.50 0.80 0.55 :end :end
Sphere: centre 9.20 14.80 0.48 radius 0.3 texture: color 0.58 0.72 0.70 :end :end
Cylinder: start 9.20 15.60 0 end 9.20 15.60 1.30 radius 0.2 texture: color 0.66 0.64 0.85 :end :end
Sphere: centre 9.20 16.40 0.36 radius 0.3 texture: color 0.73 0.57 0.50 :end :end
Cylinder: start 9.20 17.20 0 end 9.20 17.20 0.90 radius 0.2 texture: color 0.81 0.49 0.65 :end :end
Sphere: centre 9.20 18.00 0.54 radius 0.3 texture: color 0.89 0.41 0.80 :end :end
Cylinder: start 9.20 18.80 0 end 9.20 18.80 0.50 radius 0.2 texture: color 0.96 0.34 0.45 :end :end
Sphere: centre 9.20 19.60 0.42 radius 0.3 texture: color 0.34 0.96 0.60 :end :end
Cylinder: start 9.20 20.40 0 end 9.20 20.40 1.10 radius 0.2 texture: color 0.42 0.88 0.75 :end :end
Sphere: centre 9.20 21.20 0.30 radius 0.3 texture: color 0.50 0.80 0.40 :end :end
Cylinder: start 9.20 22.00 0 end 9.20 22.00 0.70 radius 0.2 texture: color 0.57 0.73 0.55 :end :end
Sphere: centre 9.20 22.80 0.48 radius 0.3 texture: color 0.65 0.65 0.70 :end :end
Cylinder: start 9.20 23.60 0 end 9.20 23.60 1.30 radius 0.2 texture: color 0.73 0.57 0.85 :end :end
Sphere: centre 9.20 24.40 0.36 radius 0.3 texture: color 0.80 0.50 0.50 :end :end
Cylinder: start 9.20 25.20 0 end 9.20 25.20 0.90 radius 0.2 texture: color 0.88 0.42 0.65 :end :end
Sphere: centre 9.20 26.00 0.54 radius 0.3 texture: color 0.96 0.34 0.80 :end :end
Cylinder: start 9.20 26.80 0 end 9.20 26.80 0.50 radius 0.2 texture: color 0.33 0.96 0.45 :end :end
Sphere: centre 9.20 27.60 0.42 radius 0.3 texture: color 0.41 0.89 0.60 :end :end
Cylinder: start 9.20 28.40 0 end 9.20 28.40 1.10 radius 0.2 texture: color 0.49 0.81 0.75 :end :end
Sphere: centre 9.20 29.20 0.30 radius 0.3 texture: color 0.57 0.73 0.40 :end :end
Cylinder: start 9.20 30.00 0 end 9.20 30.00 0.70 radius 0.2 texture: color 0.64 0.66 0.55 :end :end
Sphere: centre 9.20 30.80 0.48 radius 0.3 texture: color 0.72 0.58 0.70 :end :end
Cylinder: start 9.20 31.60 0 end 9.20 31.60 1.30 radius 0.2 texture: color 0.80 0.50 0.85 :end :end
Box: corners 9.75 -7.85 0 10.25 -7.35 1.20 texture: color 0.78 0.52 0.85 :end :end
Cone: start 10.00 -6.80 0 end 10.00 -6.80 0.70 radius start 0.3 end 0 texture: color 0.86 0.44 0.50 :end :end
Box: corners 9.75 -6.25 0 10.25 -5.75 0.80 texture: color 0.94 0.36 0.65 :end :end
Cone: start 10.00 -5.20 0 end 10.00 -5.20 1.30 radius start 0.3 end 0 texture: color 0.31 0.99 0.80 :end :end
Box: corners 9.75 -4.65 0 10.25 -4.15 0.40 texture: color 0.39 0.91 0.45 :end :end
Cone: start 10.00 -3.60 0 end 10.00 -3.60 0.90 radius start 0.3 end 0 texture: color 0.47 0.83 0.60 :end :end
Box: corners 9.75 -3.05 0 10.25 -2.55 1.00 texture: color 0.54 0.75 0.75 :end :end
Cone: start 10.00 -2.00 0 end 10.00 -2.00 0.50 radius start 0.3 end 0 texture: color 0.62 0.68 0.40 :end :end
Box: corners 9.75 -1.45 0 10.25 -0.95 0.60 texture: color 0.70 0.60 0.55 :end :end
Cone: start 10.00 -0.40 0 end 10.00 -0.40 1.10 radius start 0.3 end 0 texture: color 0.78 0.52 0.70 :end :end
Box: corners 9.75 0.15 0 10.25 0.65 1.20 texture: color 0.85 0.45 0.85 :end :end
Cone: start 10.00 1.20 0 end 10.00 1.20 0.70 radius start 0.3 end 0 texture: color 0.93 0.37 0.50 :end :end
Box: corners 9.75 1.75 0 10.25 2.25 0.80 texture: color 0.31 0.99 0.65 :end :end
Cone: start 10.00 2.80 0 end 10.00 2.80 1.30 radius start 0.3 end 0 texture: color 0.38 0.92 0.80 :end :end
Box: corners 9.75 3.35 0 10.25 3.85 0.40 texture: color 0.46 0.84 0.45 :end :end
Cone: start 10.00 4.40 0 end 10.00 4.40 0.90 radius start 0.3 end 0 texture: color 0.54 0.76 0.60 :end :end
Box: corners 9.75 4.95 0 10.25 5.45 1.00 texture: color 0.61 0.69 0.75 :end :end
Cone: start 10.00 6.00 0 end 10.00 6.00 0.50 radius start 0.3 end 0 texture: color 0.69 0.61 0.40 :end :end
Box: corners 9.75 6.55 0 10.25 7.05 0.60 texture: color 0.77 0.53 0.55 :end :end
Cone: start 10.00 7.60 0 end 10.00 7.60 1.10 radius start 0.3 end 0 texture: color 0.85 0.45 0.70 :end :end
Box: corners 9.75 8.15 0 10.25 8.65 1.20 texture: color 0.92 0.38 0.85 :end :end
Cone: start 10.00 9.20 0 end 10.00 9.20 0.70 radius start 0.3 end 0 texture: color 0.30 1.00 0.50 :end :end
Box: corners 9.75 9.75 0 10.25 10.25 0.80 texture: color 0.38 0.92 0.65 :end :end
Cone: start 10.00 10.80 0 end 10.00 10.80 1.30 radius start 0.3 end 0 texture: color 0.45 0.85 0.80 :end :end
Box: corners 9.75 11.35 0 10.25 11.85 0.40 texture: color 0.53 0.77 0.45 :end :end
Cone: start 10.00 12.40 0 end 10.00 12.40 0.90 radius start 0.3 end 0 texture: color 0.61 0.69 0.60 :end :end
Box: corners 9.75 12.95 0 10.25 13.45 1.00 texture: color 0.69 0.61 0.75 :end :end
Cone: start 10.00 14.00 0 end 10.00 14.00 0.50 radius start 0.3 end 0 texture: color 0.76 0.54 0.40 :end :end
Box: corners 9.75 14.55 0 10.25 15.05 0.60 texture: color 0.84 0.46 0.55 :end :end
Cone: start 10.00 15.60 0 end 10.00 15.60 1.10 radius start 0.3 end 0 texture: color 0.92 0.38 0.70 :end :end
Box: corners 9.75 16.15 0 10.25 16.65 1.20 texture: color 0.99 0.31 0.85 :end :end
Cone: start 10.00 17.20 0 end 10.00 17.20 0.70 radius start 0.3 end 0 texture: color 0.37 0.93 0.50 :end :end
Box: corners 9.75 17.75 0 10.25 18.25 0.80 texture: color 0.45 0.85 0.65 :end :end
Cone: start 10.00 18.80 0 end 10.00 18.80 1.30 radius start 0.3 end 0 texture: color 0.52 0.78 0.80 :end :end
Box: corners 9.75 19.35 0 10.25 19.85 0.40 texture: color 0.60 0.70 0.45 :end :end
Cone: start 10.00 20.40 0 end 10.00 20.40 0.90 radius start 0.3 end 0 texture: color 0.68 0.62 0.60 :end :end
Box: corners 9.75 20.95 0 10.25 21.45 1.00 texture: color 0.75 0.54 0.75 :end :end
Cone: start 10.00 22.00 0 end 10.00 22.00 0.50 radius start 0.3 end 0 texture: color 0.83 0.47 0.40 :end :end
Box: corners 9.75 22.55 0 10.25 23.05 0.60 texture: color 0.91 0.39 0.55 :end :end
Cone: start 10.00 23.60 0 end 10.00 23.60 1.10 radius start 0.3 end 0 texture: color 0.99 0.31 0.70 :end :end
Box: corners 9.75 24.15 0 10.25 24.65 1.20 texture: color 0.36 0.94 0.85 :end :end
Cone: start 10.00 25.20 0 end 10.00 25.20 0.70 radius start 0.3 end 0 texture: color 0.44 0.86 0.50 :end :end
Box: corners 9.75 25.75 0 10.25 26.25 0.80 texture: color 0.52 0.78 0.65 :end :end
Cone: start 10.00 26.80 0 end 10.00 26.80 1.30 radius start 0.3 end 0 texture: color 0.59 0.71 0.80 :end :end
Box: corners 9.75 27.35 0 10.25 27.85 0.40 texture: color 0.67 0.63 0.45 :end :end
Cone: start 10.00 28.40 0 end 10.00 28.40 0.90 radius start 0.3 end 0 texture: color 0.75 0.55 0.60 :end :end
Box: corners 9.75 28.95 0 10.25 29.45 1.00 texture: color 0.82 0.47 0.75 :end :end
Cone: start 10.00 30.00 0 end 10.00 30.00 0.50 radius start 0.3 end 0 texture: color 0.90 0.40 0.40 :end :end
Box: corners 9.75 30.55 0 10.25 31.05 0.60 texture: color 0.98 0.32 0.55 :end :end
Cone: start 10.00 31.60 0 end 10.00 31.60 1.10 radius start 0.3 end 0 texture: color 0.36 0.94 0.70 :end :end
Cylinder: start 10.80 -7.60 0 end 10.80 -7.60 1.00 radius 0.2 texture: color 0.34 0.96 0.70 :end :end
Sphere: centre 10.80 -6.80 0.57 radius 0.3 texture: color 0.42 0.88 0.85 :end :end
Cylinder: start 10.80 -6.00 0 end 10.80 -6.00 0.60 radius 0.2 texture: color 0.50 0.80 0.50 :end :end
Sphere: centre 10.80 -5.20 0.45 radius 0.3 texture: color 0.57 0.73 0.65 :end :end
Cylinder: start 10.80 -4.40 0 end 10.80 -4.40 1.20 radius 0.2 texture: color 0.65 0.65 0.80 :end :end
Sphere: centre 10.80 -3.60 0.33 radius 0.3 texture: color 0.73 0.57 0.45 :end :end
Cylinder: start 10.80 -2.80 0 end 10.80 -2.80 0.80 radius 0.2 texture: color 0.80 0.50 0.60 :end :end
Sphere: centre 10.80 -2.00 0.51 radius 0.3 texture: color 0.88 0.42 0.75 :end :end
Cylinder: start 10.80 -1.20 0 end 10.80 -1.20 0.40 radius 0.2 texture: color 0.96 0.34 0.40 :end :end
Sphere: centre 10.80 -0.40 0.39 radius 0.3 texture: color 0.33 0.96 0.55 :end :end
Cylinder: start 10.80 0.40 0 end 10.80 0.40 1.00 radius 0.2 texture: color 0.41 0.89 0.70 :end :end
Sphere: centre 10.80 1.20 0.57 radius 0.3 texture: color 0.49 0.81 0.85 :end :end
Cylinder: start 10.80 2.00 0 end 10.80 2.00 0.60 radius 0.2 texture: color 0.57 0.73 0.50 :end :end
Sphere: centre 10.80 2.80 0.45 radius 0.3 texture: color 0.64 0.66 0.65 :end :end
Cylinder: start 10.80 3.60 0 end 10.80 3.60 1.20 radius 0.2 texture: color 0.72 0.58 0.80 :end :end
Sphere: centre 10.80 4.40 0.33 radius 0.3 texture: color 0.80 0.50 0.45 :end :end
Cylinder: start 10.80 5.20 0 end 10.80 5.20 0.80 radius 0.2 texture: color 0.87 0.43 0.60 :end :end
Sphere: centre 10.80 6.00 0.51 radius 0.3 texture: color 0.95 0.35 0.75 :end :end
Cylinder: start 10.80 6.80 0 end 10.80 6.80 0.40 radius 0.2 texture: color 0.33 0.97 0.40 :end :end
Sphere: centre 10.80 7.60 0.39 radius 0.3 texture: color 0.40 0.90 0.55 :end :end
Cylinder: start 10.80 8.40 0 end 10.80 8.40 1.00 radius 0.2 texture: color 0.48 0.82 0.70 :end :end
Sphere: centre 10.80 9.20 0.57 radius 0.3 texture: color 0.56 0.74 0.85 :end :end
Cylinder: start 10.80 10.00 0 end 10.80 10.00 0.60 radius 0.2 texture: color 0.64 0.66 0.50 :end :end
Sphere: centre 10.80 10.80 0.45 radius 0.3 texture: color 0.71 0.59 0.65 :end :end
Cylinder: start 10.80 11.60 0 end 10.80 11.60 1.20 radius 0.2 texture: color 0.79 0.51 0.80 :end :end
Sphere: centre 10.80 12.40 0.33 radius 0.3 texture: color 0.87 0.43 0.45 :end :end
Cylinder: start 10.80 13.20 0 end 10.80 13.20 0.80 radius 0.2 texture: color 0.94 0.36 0.60 :end :end
Sphere: centre 10.80 14.00 0.51 radius 0.3 texture: color 0.32 0.98 0.75 :end :end
Cylinder: start 10.80 14.80 0 end 10.80 14.80 0.40 radius 0.2 texture: color 0.40 0.90 0.40 :end :end
Sphere: centre 10.80 15.60 0.39 radius 0.3 texture: color 0.47 0.82 0.55 :end :end
Cylinder: start 10.80 16.40 0 end 10.80 16.40 1.00 radius 0.2 texture: color 0.55 0.75 0.70 :end :end
Sphere: centre 10.80 17.20 0.57 radius 0.3 texture: color 0.63 0.67 0.85 :end :end
Cylinder: start 10.80 18.00 0 end 10.80 18.00 0.60 radius 0.2 texture: color 0.71 0.59 0.50 :end :end
Sphere: centre 10.80 18.80 0.45 radius 0.3 texture: color 0.78 0.52 0.65 :end :end
Cylinder: start 10.80 19.60 0 end 10.80 19.60 1.20 radius 0.2 texture: color 0.86 0.44 0.80 :end :end
Sphere: centre 10.80 20.40 0.33 radius 0.3 texture: color 0.94 0.36 0.45 :end :end
Cylinder: start 10.80 21.20 0 end 10.80 21.20 0.80 radius 0.2 texture: color 0.31 0.99 0.60 :end :end
Sphere: centre 10.80 22.00 0.51 radius 0.3 texture: color 0.39 0.91 0.75 :end :end
Cylinder: start 10.80 22.80 0 end 10.80 22.80 0.40 radius 0.2 texture: color 0.47 0.83 0.40 :end :end
Sphere: centre 10.80 23.60 0.39 radius 0.3 texture: color 0.54 0.75 0.55 :end :end
Cylinder: start 10.80 24.40 0 end 10.80 24.40 1.00 radius 0.2 texture: color 0.62 0.68 0.70 :end :end
Sphere: centre 10.80 25.20 0.57 radius 0.3 texture: color 0.70 0.60 0.85 :end :end
Cylinder: start 10.80 26.00 0 end 10.80 26.00 0.60 radius 0.2 texture: color 0.78 0.52 0.50 :end :end
Sphere: centre 10.80 26.80 0.45 radius 0.3 texture: color 0.85 0.45 0.65 :end :end
Cylinder: start 10.80 27.60 0 end 10.80 27.60 1.20 radius 0.2 texture: color 0.93 0.37 0.80 :end :end
Sphere: centre 10.80 28.40 0.33 radius 0.3 texture: color 0.31 0.99 0.45 :end :end
Cylinder: start 10.80 29.20 0 end 10.80 29.20 0.80 radius 0.2 texture: color 0.38 0.92 0.60 :end :end
Sphere: centre 10.80 30.00 0.51 radius 0.3 texture: color 0.46 0.84 0.75 :end :end
Cylinder: start 10.80 30.80 0 end 10.80 30.80 0.40 radius 0.2 texture: color 0.54 0.76 0.40 :end :end
Sphere: centre 10.80 31.60 0.39 radius 0.3 texture: color 0.61 0.69 0.55 :end :end
Cone: start 11.60 -7.60 0 end 11.60 -7.60 0.80 radius start 0.3 end 0 texture: color 0.60 0.70 0.55 :end :end
Box: corners 11.35 -7.05 0 11.85 -6.55 0.90 texture: color 0.68 0.62 0.70 :end :end
Cone: start 11.60 -6.00 0 end 11.60 -6.00 1.40 radius start 0.3 end 0 texture: color 0.75 0.54 0.85 :end :end
Box: corners 11.35 -5.45 0 11.85 -4.95 0.50 texture: color 0.83 0.47 0.50 :end :end
Cone: start 11.60 -4.40 0 end 11.60 -4.40 1.00 radius start 0.3 end 0 texture: color 0.91 0.39 0.65 :end :end
Box: corners 11.35 -3.85 0 11.85 -3.35 1.10 texture: color 0.99 0.31 0.80 :end :end
Cone: start 11.60 -2.80 0 end 11.60 -2.80 0.60 radius start 0.3 end 0 texture: color 0.36 0.94 0.45 :end :end
Box: corners 11.35 -2.25 0 11.85 -1.75 0.70 texture: color 0.44 0.86 0.60 :end :end
Cone: start 11.60 -1.20 0 end 11.60 -1.20 1.20 radius start 0.3 end 0 texture: color 0.52 0.78 0.75 :end :end
Box: corners 11.35 -0.65 0 11.85 -0.15 0.30 texture: color 0.59 0.71 0.40 :end :end
Cone: start 11.60 0.40 0 end 11.60 0.40 0.80 radius start 0.3 end 0 texture: color 0.67 0.63 0.55 :end :end
Box: corners 11.35 0.95 0 11.85 1.45 0.90 texture: color 0.75 0.55 0.70 :end :end
Cone: start 11.60 2.00 0 end 11.60 2.00 1.40 radius start 0.3 end 0 texture: color 0.82 0.47 0.85 :end :end
Box: corners 11.35 2.55 0 11.85 3.05 0.50 texture: color 0.90 0.40 0.50 :end :end
Cone: start 11.60 3.60 0 end 11.60 3.60 1.00 radius start 0.3 end 0 texture: color 0.98 0.32 0.65 :end :end
Box: corners 11.35 4.15 0 11.85 4.65 1.10 texture: color 0.36 0.94 0.80 :end :end
Cone: start 11.60 5.20 0 end 11.60 5.20 0.60 radius start 0.3 end 0 texture: color 0.43 0.87 0.45 :end :end
Box: corners 11.35 5.75 0 11.85 6.25 0.70 texture: color 0.51 0.79 0.60 :end :end
Cone: start 11.60 6.80 0 end 11.60 6.80 1.20 radius start 0.3 end 0 texture: color 0.59 0.71 0.75 :end :end
Box: corners 11.35 7.35 0 11.85 7.85 0.30 texture: color 0.66 0.64 0.40 :end :end
Cone: start 11.60 8.40 0 end 11.60 8.40 0.80 radius start 0.3 end 0 texture: color 0.74 0.56 0.55 :end :end
Box: corners 11.35 8.95 0 11.85 9.45 0.90 texture: color 0.82 0.48 0.70 :end :end
Cone: start 11.60 10.00 0 end 11.60 10.00 1.40 radius start 0.3 end 0 texture: color 0.90 0.41 0.85 :end :end
Box: corners 11.35 10.55 0 11.85 11.05 0.50 texture: color 0.97 0.33 0.50 :end :end
Cone: start 11.60 11.60 0 end 11.60 11.60 1.00 radius start 0.3 end 0 texture: color 0.35 0.95 0.65 :end :end
Box: corners 11.35 12.15 0 11.85 12.65 1.10 texture: color 0.43 0.87 0.80 :end :end
Cone: start 11.60 13.20 0 end 11.60 13.20 0.60 radius start 0.3 end 0 texture: color 0.50 0.80 0.45 :end :end
Box: corners 11.35 13.75 0 11.85 14.25 0.70 texture: color 0.58 0.72 0.60 :end :end
Cone: start 11.60 14.80 0 end 11.60 14.80 1.20 radius start 0.3 end 0 texture: color 0.66 0.64 0.75 :end :end
Box: corners 11.35 15.35 0 11.85 15.85 0.30 texture: color 0.73 0.57 0.40 :end :end
Cone: start 11.60 16.40 0 end 11.60 16.40 0.80 radius start 0.3 end 0 texture: color 0.81 0.49 0.55 :end :end
Box: corners 11.35 16.95 0 11.85 17.45 0.90 texture: color 0.89 0.41 0.70 :end :end
Cone: start 11.60 18.00 0 end 11.60 18.00 1.40 radius start 0.3 end 0 texture: color 0.96 0.34 0.85 :end :end
Box: corners 11.35 18.55 0 11.85 19.05 0.50 texture: color 0.34 0.96 0.50 :end :end
Cone: start 11.60 19.60 0 end 11.60 19.60 1.00 radius start 0.3 end 0 texture: color 0.42 0.88 0.65 :end :end
Box: corners 11.35 20.15 0 11.85 20.65 1.10 texture: color 0.50 0.80 0.80 :end :end
Cone: start 11.60 21.20 0 end 11.60 21.20 0.60 radius start 0.3 end 0 texture: color 0.57 0.73 0.45 :end :end
Box: corners 11.35 21.75 0 11.85 22.25 0.70 texture: color 0.65 0.65 0.60 :end :end
Cone: start 11.60 22.80 0 end 11.60 22.80 1.20 radius start 0.3 end 0 texture: color 0.73 0.57 0.75 :end :end
Box: corners 11.35 23.35 0 11.85 23.85 0.30 texture: color 0.80 0.50 0.40 :end :end
Cone: start 11.60 24.40 0 end 11.60 24.40 0.80 radius start 0.3 end 0 texture: color 0.88 0.42 0.55 :end :end
Box: corners 11.35 24.95 0 11.85 25.45 0.90 texture: color 0.96 0.34 0.70 :end :end
Cone: start 11.60 26.00 0 end 11.60 26.00 1.40 radius start 0.3 end 0 texture: color 0.33 0.96 0.85 :end :end
Box: corners 11.35 26.55 0 11.85 27.05 0.50 texture: color 0.41 0.89 0.50 :end :end
Cone: start 11.60 27.60 0 end 11.60 27.60 1.00 radius start 0.3 end 0 texture: color 0.49 0.81 0.65 :end :end
Box: corners 11.35 28.15 0 11.85 28.65 1.10 texture: color 0.57 0.73 0.80 :end :end
Cone: start 11.60 29.20 0 end 11.60 29.20 0.60 radius start 0.3 end 0 texture: color 0.64 0.66 0.45 :end :end
Box: corners 11.35 29.75 0 11.85 30.25 0.70 texture: color 0.72 0.58 0.60 :end :end
Cone: start 11.60 30.80 0 end 11.60 30.80 1.20 radius start 0.3 end 0 texture: color 0.80 0.50 0.75 :end :end
Box: corners 11.35 31.35 0 11.85 31.85 0.30 texture: color 0.87 0.43 0.40 :end :end
Sphere: centre 12.40 -7.60 0.30 radius 0.3 texture: color 0.86 0.44 0.40 :end :end
Cylinder: start 12.40 -6.80 0 end 12.40 -6.80 0.70 radius 0.2 texture: color 0.94 0.36 0.55 :end :end
Sphere: centre 12.40 -6.00 0.48 radius 0.3 texture: color 0.31 0.99 0.70 :end :end
Cylinder: start 12.40 -5.20 0 end 12.40 -5.20 1.30 radius 0.2 texture: color 0.39 0.91 0.85 :end :end
Sphere: centre 12.40 -4.40 0.36 radius 0.3 texture: color 0.47 0.83 0.50 :end :end
Cylinder: start 12.40 -3.60 0 end 12.40 -3.60 0.90 radius 0.2 texture: color 0.54 0.75 0.65 :end :end
Sphere: centre 12.40 -2.80 0.54 radius 0.3 texture: color 0.62 0.68 0.80 :end :end
Cylinder: start 12.40 -2.00 0 end 12.40 -2.00 0.50 radius 0.2 texture: color 0.70 0.60 0.45 :end :end
Sphere: centre 12.40 -1.20 0.42 radius 0.3 texture: color 0.78 0.52 0.60 :end :end
Cylinder: start 12.40 -0.40 0 end 12.40 -0.40 1.10 radius 0.2 texture: color 0.85 0.45 0.75 :end :end
Sphere: centre 12.40 0.40 0.30 radius 0.3 texture: color 0.93 0.37 0.40 :end :end
Cylinder: start 12.40 1.20 0 end 12.40 1.20 0.70 radius 0.2 texture: color 0.31 0.99 0.55 :end :end
Sphere: centre 12.40 2.00 0.48 radius 0.3 texture: color 0.38 0.92 0.70 :end :end
Cylinder: start 12.40 2.80 0 end 12.40 2.80 1.30 radius 0.2 texture: color 0.46 0.84 0.85 :end :end
Sphere: centre 12.40 3.60 0.36 radius 0.3 texture: color 0.54 0.76 0.50 :end :end
Cylinder: start 12.40 4.40 0 end 12.40 4.40 0.90 radius 0.2 texture: color 0.61 0.69 0.65 :end :end
Sphere: centre 12.40 5.20 0.54 radius 0.3 texture: color 0.69 0.61 0.80 :end :end
Cylinder: start 12.40 6.00 0 end 12.40 6.00 0.50 radius 0.2 texture: color 0.77 0.53 0.45 :end :end
Sphere: centre 12.40 6.80 0.42 radius 0.3 texture: color 0.85 0.45 0.60 :end :end
Cylinder: start 12.40 7.60 0 end 12.40 7.60 1.10 radius 0.2 texture: color 0.92 0.38 0.75 :end :end
Sphere: centre 12.40 8.40 0.30 radius 0.3 texture: color 0.30 1.00 0.40 :end :end
Cylinder: start 12.40 9.20 0 end 12.40 9.20 0.70 radius 0.2 texture: color 0.38 0.92 0.55 :end :end
Sphere: centre 12.40 10.00 0.48 radius 0.3 texture: color 0.45 0.85 0.70 :end :end
Cylinder: start 12.40 10.80 0 end 12.40 10.80 1.30 radius 0.2 texture: color 0.53 0.77 0.85 :end :end
Sphere: centre 12.40 11.60 0.36 radius 0.3 texture: color 0.61 0.69 0.50 :end :end
Cylinder: start 12.40 12.40 0 end 12.40 12.40 0.90 radius 0.2 texture: color 0.69 0.61 0.65 :end :end
Sphere: centre 12.40 13.20 0.54 radius 0.3 texture: color 0.76 0.54 0.80 :end :end
Cylinder: start 12.40 14.00 0 end 12.40 14.00 0.50 radius 0.2 texture: color 0.84 0.46 0.45 :end :end
Sphere: centre 12.40 14.80 0.42 radius 0.3 texture: color 0.92 0.38 0.60 :end :end
Cylinder: start 12.40 15.60 0 end 12.40 15.60 1.10 radius 0.2 texture: color 0.99 0.31 0.75 :end :end
Sphere: centre 12.40 16.40 0.30 radius 0.3 texture: color 0.37 0.93 0.40 :end :end
Cylinder: start 12.40 17.20 0 end 12.40 17.20 0.70 radius 0.2 texture: color 0.45 0.85 0.55 :end :end
Sphere: centre 12.40 18.00 0.48 radius 0.3 texture: color 0.52 0.78 0.70 :end :end
Cylinder: start 12.40 18.80 0 end 12.40 18.80 1.30 radius 0.2 texture: color 0.60 0.70 0.85 :end :end
Sphere: centre 12.40 19.60 0.36 radius 0.3 texture: color 0.68 0.62 0.50 :end :end
Cylinder: start 12.40 20.40 0 end 12.40 20.40 0.90 radius 0.2 texture: color 0.75 0.54 0.65 :end :end
Sphere: centre 12.40 21.20 0.54 radius 0.3 texture: color 0.83 0.47 0.80 :end :end
Cylinder: start 12.40 22.00 0 end 12.40 22.00 0.50 radius 0.2 texture: color 0.91 0.39 0.45 :end :end
Sphere: centre 12.40 22.80 0.42 radius 0.3 texture: color 0.99 0.31 0.60 :end :end
Cylinder: start 12.40 23.60 0 end 12.40 23.60 1.10 radius 0.2 texture: color 0.36 0.94 0.75 :end :end
Sphere: centre 12.40 24.40 0.30 radius 0.3 texture: color 0.44 0.86 0.40 :end :end
Cylinder: start 12.40 25.20 0 end 12.40 25.20 0.70 radius 0.2 texture: color 0.52 0.78 0.55 :end :end
Sphere: centre 12.40 26.00 0.48 radius 0.3 texture: color 0.59 0.71 0.70 :end :end
Cylinder: start 12.40 26.80 0 end 12.40 26.80 1.30 radius 0.2 texture: color 0.67 0.63 0.85 :end :end
Sphere: centre 12.40 27.60 0.36 radius 0.3 texture: color 0.75 0.55 0.50 :end :end
Cylinder: start 12.40 28.40 0 end 12.40 28.40 0.90 radius 0.2 texture: color 0.82 0.47 0.65 :end :end
Sphere: centre 12.40 29.20 0.54 radius 0.3 texture: color 0.90 0.40 0.80 :end :end
Cylinder: start 12.40 30.00 0 end 12.40 30.00 0.50 radius 0.2 texture: color 0.98 0.32 0.45 :end :end
Sphere: centre 12.40 30.80 0.42 radius 0.3 texture: color 0.36 0.94 0.60 :end :end
Cylinder: start 12.40 31.60 0 end 12.40 31.60 1.10 radius 0.2 texture: color 0.43 0.87 0.75 :end :end
Box: corners 12.95 -7.85 0 13.45 -7.35 1.00 texture: color 0.42 0.88 0.75 :end :end
Cone: start 13.20 -6.80 0 end 13.20 -6.80 0.50 radius start 0.3 end 0 texture: color 0.50 0.80 0.40 :end :end
Box: corners 12.95 -6.25 0 13.45 -5.75 0.60 texture: color 0.57 0.73 0.55 :end :end
Cone: start 13.20 -5.20 0 end 13.20 -5.20 1.10 radius start 0.3 end 0 texture: color 0.65 0.65 0.70 :end :end
Box: corners 12.95 -4.65 0 13.45 -4.15 1.20 texture: color 0.73 0.57 0.85 :end :end
Cone: start 13.20 -3.60 0 end 13.20 -3.60 0.70 radius start 0.3 end 0 texture: color 0.80 0.50 0.50 :end :end
Box: corners 12.95 -3.05 0 13.45 -2.55 0.80 texture: color 0.88 0.42 0.65 :end :end
Cone: start 13.20 -2.00 0 end 13.20 -2.00 1.30 radius start 0.3 end 0 texture: color 0.96 0.34 0.80 :end :end
Box: corners 12.95 -1.45 0 13.45 -0.95 0.40 texture: color 0.33 0.96 0.45 :end :end
Cone: start 13.20 -0.40 0 end 13.20 -0.40 0.90 radius start 0.3 end 0 texture: color 0.41 0.89 0.60 :end :end
Box: corners 12.95 0.15 0 13.45 0.65 1.00 texture: color 0.49 0.81 0.75 :end :end
Cone: start 13.20 1.20 0 end 13.20 1.20 0.50 radius start 0.3 end 0 texture: color 0.57 0.73 0.40 :end :end
Box: corners 12.95 1.75 0 13.45 2.25 0.60 texture: color 0.64 0.66 0.55 :end :end
Cone: start 13.20 2.80 0 end 13.20 2.80 1.10 radius start 0.3 end 0 texture: color 0.72 0.58 0.70 :end :end
Box: corners 12.95 3.35 0 13.45 3.85 1.20 texture: color 0.80 0.50 0.85 :end :end
Cone: start 13.20 4.40 0 end 13.20 4.40 0.70 radius start 0.3 end 0 texture: color 0.87 0.43 0.50 :end :end
Box: corners 12.95 4.95 0 13.45 5.45 0.80 texture: color 0.95 0.35 0.65 :end :end
Cone: start 13.20 6.00 0 end 13.20 6.00 1.30 radius start 0.3 end 0 texture: color 0.33 0.97 0.80 :end :end
Box: corners 12.95 6.55 0 13.45 7.05 0.40 texture: color 0.40 0.90 0.45 :end :end
Cone: start 13.20 7.60 0 end 13.20 7.60 0.90 radius start 0.3 end 0 texture: color 0.48 0.82 0.60 :end :end
Box: corners 12.95 8.15 0 13.45 8.65 1.00 texture: color 0.56 0.74 0.75 :end :end
Cone: start 13.20 9.20 0 end 13.20 9.20 0.50 radius start 0.3 end 0 texture: color 0.64 0.66 0.40 :end :end
Box: corners 12.95 9.75 0 13.45 10.25 0.60 texture: color 0.71 0.59 0.55 :end :end
Cone: start 13.20 10.80 0 end 13.20 10.80 1.10 radius start 0.3 end 0 texture: color 0.79 0.51 0.70 :end :end
Box: corners 12.95 11.35 0 13.45 11.85 1.20 texture: color 0.87 0.43 0.85 :end :end
Cone: start 13.20 12.40 0 end 13.20 12.40 0.70 radius start 0.3 end 0 texture: color 0.94 0.36 0.50 :end :end
Box: corners 12.95 12.95 0 13.45 13.45 0.80 texture: color 0.32 0.98 0.65 :end :end
Cone: start 13.20 14.00 0 end 13.20 14.00 1.30 radius start 0.3 end 0 texture: color 0.40 0.90 0.80 :end :end
Box: corners 12.95 14.55 0 13.45 15.05 0.40 texture: color 0.47 0.82 0.45 :end :end
Cone: start 13.20 15.60 0 end 13.20 15.60 0.90 radius start 0.3 end 0 texture: color 0.55 0.75 0.60 :end :end
Box: corners 12.95 16.15 0 13.45 16.65 1.00 texture: color 0.63 0.67 0.75 :end :end
Cone: start 13.20 17.20 0 end 13.20 17.20 0.50 radius start 0.3 end 0 texture: color 0.71 0.59 0.40 :end :end
Box: corners 12.95 17.75 0 13.45 18.25 0.60 texture: color 0.78 0.52 0.55 :end :end
Cone: start 13.20 18.80 0 end 13.20 18.80 1.10 radius start 0.3 end 0 texture: color 0.86 0.44 0.70 :end :end
Box: corners 12.95 19.35 0 13.45 19.85 1.20 texture: color 0.94 0.36 0.85 :end :end
Cone: start 13.20 20.40 0 end 13.20 20.40 0.70 radius start 0.3 end 0 texture: color 0.31 0.99 0.50 :end :end
Box: corners 12.95 20.95 0 13.45 21.45 0.80 texture: color 0.39 0.91 0.65 :end :end
Cone: start 13.20 22.00 0 end 13.20 22.00 1.30 radius start 0.3 end 0 texture: color 0.47 0.83 0.80 :end :end
Box: corners 12.95 22.55 0 13.45 23.05 0.40 texture: color 0.54 0.75 0.45 :end :end
Cone: start 13.20 23.60 0 end 13.20 23.60 0.90 radius start 0.3 end 0 texture: color 0.62 0.68 0.60 :end :end
Box: corners 12.95 24.15 0 13.45 24.65 1.00 texture: color 0.70 0.60 0.75 :end :end
Cone: start 13.20 25.20 0 end 13.20 25.20 0.50 radius start 0.3 end 0 texture: color 0.78 0.52 0.40 :end :end
Box: corners 12.95 25.75 0 13.45 26.25 0.60 texture: color 0.85 0.45 0.55 :end :end
Cone: start 13.20 26.80 0 end 13.20 26.80 1.10 radius start 0.3 end 0 texture: color 0.93 0.37 0.70 :end :end
Box: corners 12.95 27.35 0 13.45 27.85 1.20 texture: color 0.31 0.99 0.85 :end :end
Cone: start 13.20 28.40 0 end 13.20 28.40 0.70 radius start 0.3 end 0 texture: color 0.38 0.92 0.50 :end :end
Box: corners 12.95 28.95 0 13.45 29.45 0.80 texture: color 0.46 0.84 0.65 :end :end
Cone: start 13.20 30.00 0 end 13.20 30.00 1.30 radius start 0.3 end 0 texture: color 0.54 0.76 0.80 :end :end
Box: corners 12.95 30.55 0 13.45 31.05 0.40 texture: color 0.61 0.69 0.45 :end :end
Cone: start 13.20 31.60 0 end 13.20 31.60 0.90 radius start 0.3 end 0 texture: color 0.69 0.61 0.60 :end :end
Cylinder: start 14.00 -7.60 0 end 14.00 -7.60 0.80 radius 0.2 texture: color 0.68 0.62 0.60 :end :end
Sphere: centre 14.00 -6.80 0.51 radius 0.3 texture: color 0.75 0.54 0.75 :end :end
Cylinder: start 14.00 -6.00 0 end 14.00 -6.00 0.40 radius 0.2 texture: color 0.83 0.47 0.40 :end :end
Sphere: centre 14.00 -5.20 0.39 radius 0.3 texture: color 0.91 0.39 0.55 :end :end
Cylinder: start 14.00 -4.40 0 end 14.00 -4.40 1.00 radius 0.2 texture: color 0.99 0.31 0.70 :end :end
Sphere: centre 14.00 -3.60 0.57 radius 0.3 texture: color 0.36 0.94 0.85 :end :end
Cylinder: start 14.00 -2.80 0 end 14.00 -2.80 0.60 radius 0.2 texture: color 0.44 0.86 0.50 :end :end
Sphere: centre 14.00 -2.00 0.45 radius 0.3 texture: color 0.52 0.78 0.65 :end :end
Cylinder: start 14.00 -1.20 0 end 14.00 -1.20 1.20 radius 0.2 texture: color 0.59 0.71 0.80 :end :end
Sphere: centre 14.00 -0.40 0.33 radius 0.3 texture: color 0.67 0.63 0.45 :end :end
Cylinder: start 14.00 0.40 0 end 14.00 0.40 0.80 radius 0.2 texture: color 0.75 0.55 0.60 :end :end
Sphere: centre 14.00 1.20 0.51 radius 0.3 texture: color 0.82 0.47 0.75 :end :end
Cylinder: start 14.00 2.00 0 end 14.00 2.00 0.40 radius 0.2 texture: color 0.90 0.40 0.40 :end :end
Sphere: centre 14.00 2.80 0.39 radius 0.3 texture: color 0.98 0.32 0.55 :end :end
Cylinder: start 14.00 3.60 0 end 14.00 3.60 1.00 radius 0.2 texture: color 0.36 0.94 0.70 :end :end
Sphere: centre 14.00 4.40 0.57 radius 0.3 texture: color 0.43 0.87 0.85 :end :end
Cylinder: start 14.00 5.20 0 end 14.00 5.20 0.60 radius 0.2 texture: color 0.51 0.79 0.50 :end :end
Sphere: centre 14.00 6.00 0.45 radius 0.3 texture: color 0.59 0.71 0.65 :end :end
Cylinder: start 14.00 6.80 0 end 14.00 6.80 1.20 radius 0.2 texture: color 0.66 0.64 0.80 :end :end
Sphere: centre 14.00 7.60 0.33 radius 0.3 texture: color 0.74 0.56 0.45 :end :end
Cylinder: start 14.00 8.40 0 end 14.00 8.40 0.80 radius 0.2 texture: color 0.82 0.48 0.60 :end :end
Sphere: centre 14.00 9.20 0.51 radius 0.3 texture: color 0.90 0.41 0.75 :end :end
Cylinder: start 14.00 10.00 0 end 14.00 10.00 0.40 radius 0.2 texture: color 0.97 0.33 0.40 :end :end
Sphere: centre 14.00 10.80 0.39 radius 0.3 texture: color 0.35 0.95 0.55 :end :end
Cylinder: start 14.00 11.60 0 end 14.00 11.60 1.00 radius 0.2 texture: color 0.43 0.87 0.70 :end :end
Sphere: centre 14.00 12.40 0.57 radius 0.3 texture: color 0.50 0.80 0.85 :end :end
Cylinder: start 14.00 13.20 0 end 14.00 13.20 0.60 radius 0.2 texture: color 0.58 0.72 0.50 :end :end
Sphere: centre 14.00 14.00 0.45 radius 0.3 texture: color 0.66 0.64 0.65 :end :end
Cylinder: start 14.00 14.80 0 end 14.00 14.80 1.20 radius 0.2 texture: color 0.73 0.57 0.80 :end :end
Sphere: centre 14.00 15.60 0.33 radius 0.3 texture: color 0.81 0.49 0.45 :end :end
Cylinder: start 14.00 16.40 0 end 14.00 16.40 0.80 radius 0.2 texture: color 0.89 0.41 0.60 :end :end
Sphere: centre 14.00 17.20 0.51 radius 0.3 texture: color 0.96 0.34 0.75 :end :end
Cylinder: start 14.00 18.00 0 end 14.00 18.00 0.40 radius 0.2 texture: color 0.34 0.96 0.40 :end :end
Sphere: centre 14.00 18.80 0.39 radius 0.3 texture: color 0.42 0.88 0.55 :end :end
Cylinder: start 14.00 19.60 0 end 14.00 19.60 1.00 radius 0.2 texture: color 0.50 0.80 0.70 :end :end
Sphere: centre 14.00 20.40 0.57 radius 0.3 texture: color 0.57 0.73 0.85 :end :end
Cylinder: start 14.00 21.20 0 end 14.00 21.20 0.60 radius 0.2 texture: color 0.65 0.65 0.50 :end :end
Sphere: centre 14.00 22.00 0.45 radius 0.3 texture: color 0.73 0.57 0.65 :end :end
Cylinder: start 14.00 22.80 0 end 14.00 22.80 1.20 radius 0.2 texture: color 0.80 0.50 0.80 :end :end
Sphere: centre 14.00 23.60 0.33 radius 0.3 texture: color 0.88 0.42 0.45 :end :end
Cylinder: start 14.00 24.40 0 end 14.00 24.40 0.80 radius 0.2 texture: color 0.96 0.34 0.60 :end :end
Sphere: centre 14.00 25.20 0.51 radius 0.3 texture: color 0.33 0.96 0.75 :end :end
Cylinder: start 14.00 26.00 0 end 14.00 26.00 0.40 radius 0.2 texture: color 0.41 0.89 0.40 :end :end
Sphere: centre 14.00 26.80 0.39 radius 0.3 texture: color 0.49 0.81 0.55 :end :end
Cylinder: start 14.00 27.60 0 end 14.00 27.60 1.00 radius 0.2 texture: color 0.57 0.73 0.70 :end :end
Sphere: centre 14.00 28.40 0.57 radius 0.3 texture: color 0.64 0.66 0.85 :end :end
Cylinder: start 14.00 29.20 0 end 14.00 29.20 0.60 radius 0.2 texture: color 0.72 0.58 0.50 :end :end
Sphere: centre 14.00 30.00 0.45 radius 0.3 texture: color 0.80 0.50 0.65 :end :end
Cylinder: start 14.00 30.80 0 end 14.00 30.80 1.20 radius 0.2 texture: color 0.87 0.43 0.80 :end :end
Sphere: centre 14.00 31.60 0.33 radius 0.3 texture: color 0.95 0.35 0.45 :end :end
Cone: start 14.80 -7.60 0 end 14.80 -7.60 0.60 radius start 0.3 end 0 texture: color 0.94 0.36 0.45 :end :end
Box: corners 14.55 -7.05 0 15.05 -6.55 0.70 texture: color 0.31 0.99 0.60 :end :end
Cone: start 14.80 -6.00 0 end 14.80 -6.00 1.20 radius start 0.3 end 0 texture: color 0.39 0.91 0.75 :end :end
Box: corners 14.55 -5.45 0 15.05 -4.95 0.30 texture: color 0.47 0.83 0.40 :end :end
Cone: start 14.80 -4.40 0 end 14.80 -4.40 0.80 radius start 0.3 end 0 texture: color 0.54 0.75 0.55 :end :end
Box: corners 14.55 -3.85 0 15.05 -3.35 0.90 texture: color 0.62 0.68 0.70 :end :end
Cone: start 14.80 -2.80 0 end 14.80 -2.80 1.40 radius start 0.3 end 0 texture: color 0.70 0.60 0.85 :end :end
Box: corners 14.55 -2.25 0 15.05 -1.75 0.50 texture: color 0.78 0.52 0.50 :end :end
Cone: start 14.80 -1.20 0 end 14.80 -1.20 1.00 radius start 0.3 end 0 texture: color 0.85 0.45 0.65 :end :end
Box: corners 14.55 -0.65 0 15.05 -0.15 1.10 texture: color 0.93 0.37 0.80 :end :end
Cone: start 14.80 0.40 0 end 14.80 0.40 0.60 radius start 0.3 end 0 texture: color 0.31 0.99 0.45 :end :end
Box: corners 14.55 0.95 0 15.05 1.45 0.70 texture: color 0.38 0.92 0.60 :end :end
Cone: start 14.80 2.00 0 end 14.80 2.00 1.20 radius start 0.3 end 0 texture: color 0.46 0.84 0.75 :end :end
Box: corners 14.55 2.55 0 15.05 3.05 0.30 texture: color 0.54 0.76 0.40 :end :end
Cone: start 14.80 3.60 0 end 14.80 3.60 0.80 radius start 0.3 end 0 texture: color 0.61 0.69 0.55 :end :end
Box: corners 14.55 4.15 0 15.05 4.65 0.90 texture: color 0.69 0.61 0.70 :end :end
Cone: start 14.80 5.20 0 end 14.80 5.20 1.40 radius start 0.3 end 0 texture: color 0.77 0.53 0.85 :end :end
Box: corners 14.55 5.75 0 15.05 6.25 0.50 texture: color 0.85 0.45 0.50 :end :end
Cone: start 14.80 6.80 0 end 14.80 6.80 1.00 radius start 0.3 end 0 texture: color 0.92 0.38 0.65 :end :end
Box: corners 14.55 7.35 0 15.05 7.85 1.10 texture: color 0.30 1.00 0.80 :end :end
Cone: start 14.80 8.40 0 end 14.80 8.40 0.60 radius start 0.3 end 0 texture: color 0.38 0.92 0.45 :end :end
Box: corners 14.55 8.95 0 15.05 9.45 0.70 texture: color 0.45 0.85 0.60 :end :end
Cone: start 14.80 10.00 0 end 14.80 10.00 1.20 radius start 0.3 end 0 texture: color 0.53 0.77 0.75 :end :end
Box: corners 14.55 10.55 0 15.05 11.05 0.30 texture: color 0.61 0.69 0.40 :end :end
Cone: start 14.80 11.60 0 end 14.80 11.60 0.80 radius start 0.3 end 0 texture: color 0.69 0.61 0.55 :end :end
Box: corners 14.55 12.15 0 15.05 12.65 0.90 texture: color 0.76 0.54 0.70 :end :end
Cone: start 14.80 13.20 0 end 14.80 13.20 1.40 radius start 0.3 end 0 texture: color 0.84 0.46 0.85 :end :end
Box: corners 14.55 13.75 0 15.05 14.25 0.50 texture: color 0.92 0.38 0.50 :end :end
Cone: start 14.80 14.80 0 end 14.80 14.80 1.00 radius start 0.3 end 0 texture: color 0.99 0.31 0.65 :end :end
Box: corners 14.55 15.35 0 15.05 15.85 1.10 texture: color 0.37 0.93 0.80 :end :end
Cone: start 14.80 16.40 0 end 14.80 16.40 0.60 radius start 0.3 end 0 texture: color 0.45 0.85 0.45 :end :end
Box: corners 14.55 16.95 0 15.05 17.45 0.70 texture: color 0.52 0.78 0.60 :end :end
Cone: start 14.80 18.00 0 end 14.80 18.00 1.20 radius start 0.3 end 0 texture: color 0.60 0.70 0.75 :end :end
Box: corners 14.55 18.55 0 15.05 19.05 0.30 texture: color 0.68 0.62 0.40 :end :end
Cone: start 14.80 19.60 0 end 14.80 19.60 0.80 radius start 0.3 end 0 texture: color 0.75 0.54 0.55 :end :end
Box: corners 14.55 20.15 0 15.05 20.65 0.90 texture: color 0.83 0.47 0.70 :end :end
Cone: start 14.80 21.20 0 end 14.80 21.20 1.40 radius start 0.3 end 0 texture: color 0.91 0.39 0.85 :end :end
Box: corners 14.55 21.75 0 15.05 22.25 0.50 texture: color 0.99 0.31 0.50 :end :end
Cone: start 14.80 22.80 0 end 14.80 22.80 1.00 radius start 0.3 end 0 texture: color 0.36 0.94 0.65 :end :end
Box: corners 14.55 23.35 0 15.05 23.85 1.10 texture: color 0.44 0.86 0.80 :end :end
Cone: start 14.80 24.40 0 end 14.80 24.40 0.60 radius start 0.3 end 0 texture: color 0.52 0.78 0.45 :end :end
Box: corners 14.55 24.95 0 15.05 25.45 0.70 texture: color 0.59 0.71 0.60 :end :end
Cone: start 14.80 26.00 0 end 14.80 26.00 1.20 radius start 0.3 end 0 texture: color 0.67 0.63 0.75 :end :end
Box: corners 14.55 26.55 0 15.05 27.05 0.30 texture: color 0.75 0.55 0.40 :end :end
Cone: start 14.80 27.60 0 end 14.80 27.60 0.80 radius start 0.3 end 0 texture: color 0.82 0.47 0.55 :end :end
Box: corners 14.55 28.15 0 15.05 28.65 0.90 texture: color 0.90 0.40 0.70 :end :end
Cone: start 14.80 29.20 0 end 14.80 29.20 1.40 radius start 0.3 end 0 texture: color 0.98 0.32 0.85 :end :end
Box: corners 14.55 29.75 0 15.05 30.25 0.50 texture: color 0.36 0.94 0.50 :end :end
Cone: start 14.80 30.80 0 end 14.80 30.80 1.00 radius start 0.3 end 0 texture: color 0.43 0.87 0.65 :end :end
Box: corners 14.55 31.35 0 15.05 31.85 1.10 texture: color 0.51 0.79 0.80 :end :end
Sphere: centre 15.60 -7.60 0.54 radius 0.3 texture: color 0.50 0.80 0.80 :end :end
Cylinder: start 15.60 -6.80 0 end 15.60 -6.80 0.50 radius 0.2 texture: color 0.57 0.73 0.45 :end :end
Sphere: centre 15.60 -6.00 0.42 radius 0.3 texture: color 0.65 0.65 0.60 :end :end
Cylinder: start 15.60 -5.20 0 end 15.60 -5.20 1.10 radius 0.2 texture: color 0.73 0.57 0.75 :end :end
Sphere: centre 15.60 -4.40 0.30 radius 0.3 texture: color 0.80 0.50 0.40 :end :end
Cylinder: start 15.60 -3.60 0 end 15.60 -3.60 0.70 radius 0.2 texture: color 0.88 0.42 0.55 :end :end
Sphere: centre 15.60 -2.80 0.48 radius 0.3 texture: color 0.96 0.34 0.70 :end :end
Cylinder: start 15.60 -2.00 0 end 15.60 -2.00 1.30 radius 0.2 texture: color 0.33 0.96 0.85 :end :end
Sphere: centre 15.60 -1.20 0.36 radius 0.3 texture: color 0.41 0.89 0.50 :end :end
Cylinder: start 15.60 -0.40 0 end 15.60 -0.40 0.90 radius 0.2 texture: color 0.49 0.81 0.65 :end :end
Sphere: centre 15.60 0.40 0.54 radius 0.3 texture: color 0.57 0.73 0.80 :end :end
Cylinder: start 15.60 1.20 0 end 15.60 1.20 0.50 radius 0.2 texture: color 0.64 0.66 0.45 :end :end
Sphere: centre 15.60 2.00 0.42 radius 0.3 texture: color 0.72 0.58 0.60 :end :end
Cylinder: start 15.60 2.80 0 end 15.60 2.80 1.10 radius 0.2 texture: color 0.80 0.50 0.75 :end :end
Sphere: centre 15.60 3.60 0.30 radius 0.3 texture: color 0.87 0.43 0.40 :end :end
Cylinder: start 15.60 4.40 0 end 15.60 4.40 0.70 radius 0.2 texture: color 0.95 0.35 0.55 :end :end
Sphere: centre 15.60 5.20 0.48 radius 0.3 texture: color 0.33 0.97 0.70 :end :end
Cylinder: start 15.60 6.00 0 end 15.60 6.00 1.30 radius 0.2 texture: color 0.40 0.90 0.85 :end :end
Sphere: centre 15.60 6.80 0.36 radius 0.3 texture: color 0.48 0.82 0.50 :end :end
Cylinder: start 15.60 7.60 0 end 15.60 7.60 0.90 radius 0.2 texture: color 0.56 0.74 0.65 :end :end
Sphere: centre 15.60 8.40 0.54 radius 0.3 texture: color 0.64 0.66 0.80 :end :end
Cylinder: start 15.60 9.20 0 end 15.60 9.20 0.50 radius 0.2 texture: color 0.71 0.59 0.45 :end :end
Sphere: centre 15.60 10.00 0.42 radius 0.3 texture: color 0.79 0.51 0.60 :end :end
Cylinder: start 15.60 10.80 0 end 15.60 10.80 1.10 radius 0.2 texture: color 0.87 0.43 0.75 :end :end
Sphere: centre 15.60 11.60 0.30 radius 0.3 texture: color 0.94 0.36 0.40 :end :end
Cylinder: start 15.60 12.40 0 end 15.60 12.40 0.70 radius 0.2 texture: color 0.32 0.98 0.55 :end :end
Sphere: centre 15.60 13.20 0.48 radius 0.3 texture: color 0.40 0.90 0.70 :end :end
Cylinder: start 15.60 14.00 0 end 15.60 14.00 1.30 radius 0.2 texture: color 0.47 0.82 0.85 :end :end
Sphere: centre 15.60 14.80 0.36 radius 0.3 texture: color 0.55 0.75 0.50 :end :end
Cylinder: start 15.60 15.60 0 end 15.60 15.60 0.90 radius 0.2 texture: color 0.63 0.67 0.65 :end :end
Sphere: centre 15.60 16.40 0.54 radius 0.3 texture: color 0.71 0.59 0.80 :end :end
Cylinder: start 15.60 17.20 0 end 15.60 17.20 0.50 radius 0.2 texture: color 0.78 0.52 0.45 :end :end
Sphere: centre 15.60 18.00 0.42 radius 0.3 texture: color 0.86 0.44 0.60 :end :end
Cylinder: start 15.60 18.80 0 end 15.60 18.80 1.10 radius 0.2 texture: color 0.94 0.36 0.75 :end :end
Sphere: centre 15.60 19.60 0.30 radius 0.3 texture: color 0.31 0.99 0.40 :end :end
Cylinder: start 15.60 20.40 0 end 15.60 20.40 0.70 radius 0.2 texture: color 0.39 0.91 0.55 :end :end
Sphere: centre 15.60 21.20 0.48 radius 0.3 texture: color 0.47 0.83 0.70 :end :end
Cylinder: start 15.60 22.00 0 end 15.60 22.00 1.30 radius 0.2 texture: color 0.54 0.75 0.85 :end :end
Sphere: centre 15.60 22.80 0.36 radius 0.3 texture: color 0.62 0.68 0.50 :end :end
Cylinder: start 15.60 23.60 0 end 15.60 23.60 0.90 radius 0.2 texture: color 0.70 0.60 0.65 :end :end
Sphere: centre 15.60 24.40 0.54 radius 0.3 texture: color 0.78 0.52 0.80 :end :end
Cylinder: start 15.60 25.20 0 end 15.60 25.20 0.50 radius 0.2 texture: color 0.85 0.45 0.45 :end :end
Sphere: centre 15.60 26.00 0.42 radius 0.3 texture: color 0.93 0.37 0.60 :end :end
Cylinder: start 15.60 26.80 0 end 15.60 26.80 1.10 radius 0.2 texture: color 0.31 0.99 0.75 :end :end
Sphere: centre 15.60 27.60 0.30 radius 0.3 texture: color 0.38 0.92 0.40 :end :end
Cylinder: start 15.60 28.40 0 end 15.60 28.40 0.70 radius 0.2 texture: color 0.46 0.84 0.55 :end :end
Sphere: centre 15.60 29.20 0.48 radius 0.3 texture: color 0.54 0.76 0.70 :end :end
Cylinder: start 15.60 30.00 0 end 15.60 30.00 1.30 radius 0.2 texture: color 0.61 0.69 0.85 :end :end
Sphere: centre 15.60 30.80 0.36 radius 0.3 texture: color 0.69 0.61 0.50 :end :end
Cylinder: start 15.60 31.60 0 end 15.60 31.60 0.90 radius 0.2 texture: color 0.77 0.53 0.65 :end :end
Box: corners 16.15 -7.85 0 16.65 -7.35 0.80 texture: color 0.75 0.54 0.65 :end :end
Cone: start 16.40 -6.80 0 end 16.40 -6.80 1.30 radius start 0.3 end 0 texture: color 0.83 0.47 0.80 :end :end
Box: corners 16.15 -6.25 0 16.65 -5.75 0.40 texture: color 0.91 0.39 0.45 :end :end
Cone: start 16.40 -5.20 0 end 16.40 -5.20 0.90 radius start 0.3 end 0 texture: color 0.99 0.31 0.60 :end :end
Box: corners 16.15 -4.65 0 16.65 -4.15 1.00 texture: color 0.36 0.94 0.75 :end :end
Cone: start 16.40 -3.60 0 end 16.40 -3.60 0.50 radius start 0.3 end 0 texture: color 0.44 0.86 0.40 :end :end
Box: corners 16.15 -3.05 0 16.65 -2.55 0.60 texture: color 0.52 0.78 0.55 :end :end
Cone: start 16.40 -2.00 0 end 16.40 -2.00 1.10 radius start 0.3 end 0 texture: color 0.59 0.71 0.70 :end :end
Box: corners 16.15 -1.45 0 16.65 -0.95 1.20 texture: color 0.67 0.63 0.85 :end :end
Cone: start 16.40 -0.40 0 end 16.40 -0.40 0.70 radius start 0.3 end 0 texture: color 0.75 0.55 0.50 :end :end
Box: corners 16.15 0.15 0 16.65 0.65 0.80 texture: color 0.82 0.47 0.65 :end :end
Cone: start 16.40 1.20 0 end 16.40 1.20 1.30 radius start 0.3 end 0 texture: color 0.90 0.40 0.80 :end :end
Box: corners 16.15 1.75 0 16.65 2.25 0.40 texture: color 0.98 0.32 0.45 :end :end
Cone: start 16.40 2.80 0 end 16.40 2.80 0.90 radius start 0.3 end 0 texture: color 0.36 0.94 0.60 :end :end
Box: corners 16.15 3.35 0 16.65 3.85 1.00 texture: color 0.43 0.87 0.75 :end :end
Cone: start 16.40 4.40 0 end 16.40 4.40 0.50 radius start 0.3 end 0 texture: color 0.51 0.79 0.40 :end :end
Box: corners 16.15 4.95 0 16.65 5.45 0.60 texture: color 0.59 0.71 0.55 :end :end
Cone: start 16.40 6.00 0 end 16.40 6.00 1.10 radius start 0.3 end 0 texture: color 0.66 0.64 0.70 :end :end
Box: corners 16.15 6.55 0 16.65 7.05 1.20 texture: color 0.74 0.56 0.85 :end :end
Cone: start 16.40 7.60 0 end 16.40 7.60 0.70 radius start 0.3 end 0 texture: color 0.82 0.48 0.50 :end :end
Box: corners 16.15 8.15 0 16.65 8.65 0.80 texture: color 0.90 0.41 0.65 :end :end
Cone: start 16.40 9.20 0 end 16.40 9.20 1.30 radius start 0.3 end 0 texture: color 0.97 0.33 0.80 :end :end
Box: corners 16.15 9.75 0 16.65 10.25 0.40 texture: color 0.35 0.95 0.45 :end :end
Cone: start 16.40 10.80 0 end 16.40 10.80 0.90 radius start 0.3 end 0 texture: color 0.43 0.87 0.60 :end :end
Box: corners 16.15 11.35 0 16.65 11.85 1.00 texture: color 0.50 0.80 0.75 :end :end
Cone: start 16.40 12.40 0 end 16.40 12.40 0.50 radius start 0.3 end 0 texture: color 0.58 0.72 0.40 :end :end
Box: corners 16.15 12.95 0 16.65 13.45 0.60 texture: color 0.66 0.64 0.55 :end :end
Cone: start 16.40 14.00 0 end 16.40 14.00 1.10 radius start 0.3 end 0 texture: color 0.73 0.57 0.70 :end :end
Box: corners 16.15 14.55 0 16.65 15.05 1.20 texture: color 0.81 0.49 0.85 :end :end
Cone: start 16.40 15.60 0 end 16.40 15.60 0.70 radius start 0.3 end 0 texture: color 0.89 0.41 0.50 :end :end
Box: corners 16.15 16.15 0 16.65 16.65 0.80 texture: color 0.96 0.34 0.65 :end :end
Cone: start 16.40 17.20 0 end 16.40 17.20 1.30 radius start 0.3 end 0 texture: color 0.34 0.96 0.80 :end :end
Box: corners 16.15 17.75 0 16.65 18.25 0.40 texture: color 0.42 0.88 0.45 :end :end
Cone: start 16.40 18.80 0 end 16.40 18.80 0.90 radius start 0.3 end 0 texture: color 0.50 0.80 0.60 :end :end
Box: corners 16.15 19.35 0 16.65 19.85 1.00 texture: color 0.57 0.73 0.75 :end :end
Cone: start 16.40 20.40 0 end 16.40 20.40 0.50 radius start 0.3 end 0 texture: color 0.65 0.65 0.40 :end :end
Box: corners 16.15 20.95 0 16.65 21.45 0.60 texture: color 0.73 0.57 0.55 :end :end
Cone: start 16.40 22.00 0 end 16.40 22.00 1.10 radius start 0.3 end 0 texture: color 0.80 0.50 0.70 :end :end
Box: corners 16.15 22.55 0 16.65 23.05 1.20 texture: color 0.88 0.42 0.85 :end :end
Cone: start 16.40 23.60 0 end 16.40 23.60 0.70 radius start 0.3 end 0 texture: color 0.96 0.34 0.50 :end :end
Box: corners 16.15 24.15 0 16.65 24.65 0.80 texture: color 0.33 0.96 0.65 :end :end
Cone: start 16.40 25.20 0 end 16.40 25.20 1.30 radius start 0.3 end 0 texture: color 0.41 0.89 0.80 :end :end
Box: corners 16.15 25.75 0 16.65 26.25 0.40 texture: color 0.49 0.81 0.45 :end :end
Cone: start 16.40 26.80 0 end 16.40 26.80 0.90 radius start 0.3 end 0 texture: color 0.57 0.73 0.60 :end :end
Box: corners 16.15 27.35 0 16.65 27.85 1.00 texture: color 0.64 0.66 0.75 :end :end
Cone: start 16.40 28.40 0 end 16.40 28.40 0.50 radius start 0.3 end 0 texture: color 0.72 0.58 0.40 :end :end
Box: corners 16.15 28.95 0 16.65 29.45 0.60 texture: color 0.80 0.50 0.55 :end :end
Cone: start 16.40 30.00 0 end 16.40 30.00 1.10 radius start 0.3 end 0 texture: color 0.87 0.43 0.70 :end :end
Box: corners 16.15 30.55 0 16.65 31.05 1.20 texture: color 0.95 0.35 0.85 :end :end
Cone: start 16.40 31.60 0 end 16.40 31.60 0.70 radius start 0.3 end 0 texture: color 0.33 0.97 0.50 :end :end
Cylinder: start 17.20 -7.60 0 end 17.20 -7.60 0.60 radius 0.2 texture: color 0.31 0.99 0.50 :end :end
Sphere: centre 17.20 -6.80 0.45 radius 0.3 texture: color 0.39 0.91 0.65 :end :end
Cylinder: start 17.20 -6.00 0 end 17.20 -6.00 1.20 radius 0.2 texture: color 0.47 0.83 0.80 :end :end
Sphere: centre 17.20 -5.20 0.33 radius 0.3 texture: color 0.54 0.75 0.45 :end :end
Cylinder: start 17.20 -4.40 0 end 17.20 -4.40 0.80 radius 0.2 texture: color 0.62 0.68 0.60 :end :end
Sphere: centre 17.20 -3.60 0.51 radius 0.3 texture: color 0.70 0.60 0.75 :end :end
Cylinder: start 17.20 -2.80 0 end 17.20 -2.80 0.40 radius 0.2 texture: color 0.78 0.52 0.40 :end :end
Sphere: centre 17.20 -2.00 0.39 radius 0.3 texture: color 0.85 0.45 0.55 :end :end
Cylinder: start 17.20 -1.20 0 end 17.20 -1.20 1.00 radius 0.2 texture: color 0.93 0.37 0.70 :end :end
Sphere: centre 17.20 -0.40 0.57 radius 0.3 texture: color 0.31 0.99 0.85 :end :end
Cylinder: start 17.20 0.40 0 end 17.20 0.40 0.60 radius 0.2 texture: color 0.38 0.92 0.50 :end :end
Sphere: centre 17.20 1.20 0.45 radius 0.3 texture: color 0.46 0.84 0.65 :end :end
Cylinder: start 17.20 2.00 0 end 17.20 2.00 1.20 radius 0.2 texture: color 0.54 0.76 0.80 :end :end
Sphere: centre 17.20 2.80 0.33 radius 0.3 texture: color 0.61 0.69 0.45 :end :end
Cylinder: start 17.20 3.60 0 end 17.20 3.60 0.80 radius 0.2 texture: color 0.69 0.61 0.60 :end :end
Sphere: centre 17.20 4.40 0.51 radius 0.3 texture: color 0.77 0.53 0.75 :end :end
Cylinder: start 17.20 5.20 0 end 17.20 5.20 0.40 radius 0.2 texture: color 0.85 0.45 0.40 :end :end
Sphere: centre 17.20 6.00 0.39 radius 0.3 texture: color 0.92 0.38 0.55 :end :end
Cylinder: start 17.20 6.80 0 end 17.20 6.80 1.00 radius 0.2 texture: color 0.30 1.00 0.70 :end :end
Sphere: centre 17.20 7.60 0.57 radius 0.3 texture: color 0.38 0.92 0.85 :end :end
Cylinder: start 17.20 8.40 0 end 17.20 8.40 0.60 radius 0.2 texture: color 0.45 0.85 0.50 :end :end
Sphere: centre 17.20 9.20 0.45 radius 0.3 texture: color 0.53 0.77 0.65 :end :end
Cylinder: start 17.20 10.00 0 end 17.20 10.00 1.20 radius 0.2 texture: color 0.61 0.69 0.80 :end :end
Sphere: centre 17.20 10.80 0.33 radius 0.3 texture: color 0.69 0.61 0.45 :end :end
Cylinder: start 17.20 11.60 0 end 17.20 11.60 0.80 radius 0.2 texture: color 0.76 0.54 0.60 :end :end
Sphere: centre 17.20 12.40 0.51 radius 0.3 texture: color 0.84 0.46 0.75 :end :end
Cylinder: start 17.20 13.20 0 end 17.20 13.20 0.40 radius 0.2 texture: color 0.92 0.38 0.40 :end :end
Sphere: centre 17.20 14.00 0.39 radius 0.3 texture: color 0.99 0.31 0.55 :end :end
Cylinder: start 17.20 14.80 0 end 17.20 14.80 1.00 radius 0.2 texture: color 0.37 0.93 0.70 :end :end
Sphere: centre 17.20 15.60 0.57 radius 0.3 texture: color 0.45 0.85 0.85 :end :end
Cylinder: start 17.20 16.40 0 end 17.20 16.40 0.60 radius 0.2 texture: color 0.52 0.78 0.50 :end :end
Sphere: centre 17.20 17.20 0.45 radius 0.3 texture: color 0.60 0.70 0.65 :end :end
Cylinder: start 17.20 18.00 0 end 17.20 18.00 1.20 radius 0.2 texture: color 0.68 0.62 0.80 :end :end
Sphere: centre 17.20 18.80 0.33 radius 0.3 texture: color 0.75 0.54 0.45 :end :end
Cylinder: start 17.20 19.60 0 end 17.20 19.60 0.80 radius 0.2 texture: color 0.83 0.47 0.60 :end :end
Sphere: centre 17.20 20.40 0.51 radius 0.3 texture: color 0.91 0.39 0.75 :end :end
Cylinder: start 17.20 21.20 0 end 17.20 21.20 0.40 radius 0.2 texture: color 0.99 0.31 0.40 :end :end
Sphere: centre 17.20 22.00 0.39 radius 0.3 texture: color 0.36 0.94 0.55 :end :end
Cylinder: start 17.20 22.80 0 end 17.20 22.80 1.00 radius 0.2 texture: color 0.44 0.86 0.70 :end :end
Sphere: centre 17.20 23.60 0.57 radius 0.3 texture: color 0.52 0.78 0.85 :end :end
Cylinder: start 17.20 24.40 0 end 17.20 24.40 0.60 radius 0.2 texture: color 0.59 0.71 0.50 :end :end
Sphere: centre 17.20 25.20 0.45 radius 0.3 texture: color 0.67 0.63 0.65 :end :end
Cylinder: start 17.20 26.00 0 end 17.20 26.00 1.20 radius 0.2 texture: color 0.75 0.55 0.80 :end :end
Sphere: centre 17.20 26.80 0.33 radius 0.3 texture: color 0.82 0.47 0.45 :end :end
Cylinder: start 17.20 27.60 0 end 17.20 27.60 0.80 radius 0.2 texture: color 0.90 0.40 0.60 :end :end
Sphere: centre 17.20 28.40 0.51 radius 0.3 texture: color 0.98 0.32 0.75 :end :end
Cylinder: start 17.20 29.20 0 end 17.20 29.20 0.40 radius 0.2 texture: color 0.36 0.94 0.40 :end :end
Sphere: centre 17.20 30.00 0.39 radius 0.3 texture: color 0.43 0.87 0.55 :end :end
Cylinder: start 17.20 30.80 0 end 17.20 30.80 1.00 radius 0.2 texture: color 0.51 0.79 0.70 :end :end
Sphere: centre 17.20 31.60 0.57 radius 0.3 texture: color 0.59 0.71 0.85 :end :end
Cone: start 18.00 -7.60 0 end 18.00 -7.60 1.40 radius start 0.3 end 0 texture: color 0.57 0.73 0.85 :end :end
Box: corners 17.75 -7.05 0 18.25 -6.55 0.50 texture: color 0.65 0.65 0.50 :end :end
Cone: start 18.00 -6.00 0 end 18.00 -6.00 1.00 radius start 0.3 end 0 texture: color 0.73 0.57 0.65 :end :end
Box: corners 17.75 -5.45 0 18.25 -4.95 1.10 texture: color 0.80 0.50 0.80 :end :end
Cone: start 18.00 -4.40 0 end 18.00 -4.40 0.60 radius start 0.3 end 0 texture: color 0.88 0.42 0.45 :end :end
Box: corners 17.75 -3.85 0 18.25 -3.35 0.70 texture: color 0.96 0.34 0.60 :end :end
Cone: start 18.00 -2.80 0 end 18.00 -2.80 1.20 radius start 0.3 end 0 texture: color 0.33 0.96 0.75 :end :end
Box: corners 17.75 -2.25 0 18.25 -1.75 0.30 texture: color 0.41 0.89 0.40 :end :end
Cone: start 18.00 -1.20 0 end 18.00 -1.20 0.80 radius start 0.3 end 0 texture: color 0.49 0.81 0.55 :end :end
Box: corners 17.75 -0.65 0 18.25 -0.15 0.90 texture: color 0.57 0.73 0.70 :end :end
Cone: start 18.00 0.40 0 end 18.00 0.40 1.40 radius start 0.3 end 0 texture: color 0.64 0.66 0.85 :end :end
Box: corners 17.75 0.95 0 18.25 1.45 0.50 texture: color 0.72 0.58 0.50 :end :end
Cone: start 18.00 2.00 0 end 18.00 2.00 1.00 radius start 0.3 end 0 texture: color 0.80 0.50 0.65 :end :end
Box: corners 17.75 2.55 0 18.25 3.05 1.10 texture: color 0.87 0.43 0.80 :end :end
Cone: start 18.00 3.60 0 end 18.00 3.60 0.60 radius start 0.3 end 0 texture: color 0.95 0.35 0.45 :end :end
Box: corners 17.75 4.15 0 18.25 4.65 0.70 texture: color 0.33 0.97 0.60 :end :end
Cone: start 18.00 5.20 0 end 18.00 5.20 1.20 radius start 0.3 end 0 texture: color 0.40 0.90 0.75 :end :end
Box: corners 17.75 5.75 0 18.25 6.25 0.30 texture: color 0.48 0.82 0.40 :end :end
Cone: start 18.00 6.80 0 end 18.00 6.80 0.80 radius start 0.3 end 0 texture: color 0.56 0.74 0.55 :end :end
Box: corners 17.75 7.35 0 18.25 7.85 0.90 texture: color 0.64 0.66 0.70 :end :end
Cone: start 18.00 8.40 0 end 18.00 8.40 1.40 radius start 0.3 end 0 texture: color 0.71 0.59 0.85 :end :end
Box: corners 17.75 8.95 0 18.25 9.45 0.50 texture: color 0.79 0.51 0.50 :end :end
Cone: start 18.00 10.00 0 end 18.00 10.00 1.00 radius start 0.3 end 0 texture: color 0.87 0.43 0.65 :end :end
Box: corners 17.75 10.55 0 18.25 11.05 1.10 texture: color 0.94 0.36 0.80 :end :end
Cone: start 18.00 11.60 0 end 18.00 11.60 0.60 radius start 0.3 end 0 texture: color 0.32 0.98 0.45 :end :end
Box: corners 17.75 12.15 0 18.25 12.65 0.70 texture: color 0.40 0.90 0.60 :end :end
Cone: start 18.00 13.20 0 end 18.00 13.20 1.20 radius start 0.3 end 0 texture: color 0.47 0.82 0.75 :end :end
Box: corners 17.75 13.75 0 18.25 14.25 0.30 texture: color 0.55 0.75 0.40 :end :end
Cone: start 18.00 14.80 0 end 18.00 14.80 0.80 radius start 0.3 end 0 texture: color 0.63 0.67 0.55 :end :end
Box: corners 17.75 15.35 0 18.25 15.85 0.90 texture: color 0.71 0.59 0.70 :end :end
Cone: start 18.00 16.40 0 end 18.00 16.40 1.40 radius start 0.3 end 0 texture: color 0.78 0.52 0.85 :end :end
Box: corners 17.75 16.95 0 18.25 17.45 0.50 texture: color 0.86 0.44 0.50 :end :end
Cone: start 18.00 18.00 0 end 18.00 18.00 1.00 radius start 0.3 end 0 texture: color 0.94 0.36 0.65 :end :end
Box: corners 17.75 18.55 0 18.25 19.05 1.10 texture: color 0.31 0.99 0.80 :end :end
Cone: start 18.00 19.60 0 end 18.00 19.60 0.60 radius start 0.3 end 0 texture: color 0.39 0.91 0.45 :end :end
Box: corners 17.75 20.15 0 18.25 20.65 0.70 texture: color 0.47 0.83 0.60 :end :end
Cone: start 18.00 21.20 0 end 18.00 21.20 1.20 radius start 0.3 end 0 texture: color 0.54 0.75 0.75 :end :end
Box: corners 17.75 21.75 0 18.25 22.25 0.30 texture: color 0.62 0.68 0.40 :end :end
Cone: start 18.00 22.80 0 end 18.00 22.80 0.80 radius start 0.3 end 0 texture: color 0.70 0.60 0.55 :end :end
Box: corners 17.75 23.35 0 18.25 23.85 0.90 texture: color 0.78 0.52 0.70 :end :end
Cone: start 18.00 24.40 0 end 18.00 24.40 1.40 radius start 0.3 end 0 texture: color 0.85 0.45 0.85 :end :end
Box: corners 17.75 24.95 0 18.25 25.45 0.50 texture: color 0.93 0.37 0.50 :end :end
Cone: start 18.00 26.00 0 end 18.00 26.00 1.00 radius start 0.3 end 0 texture: color 0.31 0.99 0.65 :end :end
Box: corners 17.75 26.55 0 18.25 27.05 1.10 texture: color 0.38 0.92 0.80 :end :end
Cone: start 18.00 27.60 0 end 18.00 27.60 0.60 radius start 0.3 end 0 texture: color 0.46 0.84 0.45 :end :end
Box: corners 17.75 28.15 0 18.25 28.65 0.70 texture: color 0.54 0.76 0.60 :end :end
Cone: start 18.00 29.20 0 end 18.00 29.20 1.20 radius start 0.3 end 0 texture: color 0.61 0.69 0.75 :end :end
Box: corners 17.75 29.75 0 18.25 30.25 0.30 texture: color 0.69 0.61 0.40 :end :end
Cone: start 18.00 30.80 0 end 18.00 30.80 0.80 radius start 0.3 end 0 texture: color 0.77 0.53 0.55 :end :end
Box: corners 17.75 31.35 0 18.25 31.85 0.90 texture: color 0.85 0.45 0.70 :end :end
Sphere: centre 18.80 -7.60 0.48 radius 0.3 texture: color 0.83 0.47 0.70 :end :end
Cylinder: start 18.80 -6.80 0 end 18.80 -6.80 1.30 radius 0.2 texture: color 0.91 0.39 0.85 :end :end
Sphere: centre 18.80 -6.00 0.36 radius 0.3 texture: color 0.99 0.31 0.50 :end :end
Cylinder: start 18.80 -5.20 0 end 18.80 -5.20 0.90 radius 0.2 texture: color 0.36 0.94 0.65 :end :end
Sphere: centre 18.80 -4.40 0.54 radius 0.3 texture: color 0.44 0.86 0.80 :end :end
Cylinder: start 18.80 -3.60 0 end 18.80 -3.60 0.50 radius 0.2 texture: color 0.52 0.78 0.45 :end :end
Sphere: centre 18.80 -2.80 0.42 radius 0.3 texture: color 0.59 0.71 0.60 :end :end
Cylinder: start 18.80 -2.00 0 end 18.80 -2.00 1.10 radius 0.2 texture: color 0.67 0.63 0.75 :end :end
Sphere: centre 18.80 -1.20 0.30 radius 0.3 texture: color 0.75 0.55 0.40 :end :end
Cylinder: start 18.80 -0.40 0 end 18.80 -0.40 0.70 radius 0.2 texture: color 0.82 0.47 0.55 :end :end
Sphere: centre 18.80 0.40 0.48 radius 0.3 texture: color 0.90 0.40 0.70 :end :end
Cylinder: start 18.80 1.20 0 end 18.80 1.20 1.30 radius 0.2 texture: color 0.98 0.32 0.85 :end :end
Sphere: centre 18.80 2.00 0.36 radius 0.3 texture: color 0.36 0.94 0.50 :end :end
Cylinder: start 18.80 2.80 0 end 18.80 2.80 0.90 radius 0.2 texture: color 0.43 0.87 0.65 :end :end
Sphere: centre 18.80 3.60 0.54 radius 0.3 texture: color 0.51 0.79 0.80 :end :end
Cylinder: start 18.80 4.40 0 end 18.80 4.40 0.50 radius 0.2 texture: color 0.59 0.71 0.45 :end :end
Sphere: centre 18.80 5.20 0.42 radius 0.3 texture: color 0.66 0.64 0.60 :end :end
Cylinder: start 18.80 6.00 0 end 18.80 6.00 1.10 radius 0.2 texture: color 0.74 0.56 0.75 :end :end
Sphere: centre 18.80 6.80 0.30 radius 0.3 texture: color 0.82 0.48 0.40 :end :end
Cylinder: start 18.80 7.60 0 end 18.80 7.60 0.70 radius 0.2 texture: color 0.90 0.41 0.55 :end :end
Sphere: centre 18.80 8.40 0.48 radius 0.3 texture: color 0.97 0.33 0.70 :end :end
Cylinder: start 18.80 9.20 0 end 18.80 9.20 1.30 radius 0.2 texture: color 0.35 0.95 0.85 :end :end
Sphere: centre 18.80 10.00 0.36 radius 0.3 texture: color 0.43 0.87 0.50 :end :end
Cylinder: start 18.80 10.80 0 end 18.80 10.80 0.90 radius 0.2 texture: color 0.50 0.80 0.65 :end :end
Sphere: centre 18.80 11.60 0.54 radius 0.3 texture: color 0.58 0.72 0.80 :end :end
Cylinder: start 18.80 12.40 0 end 18.80 12.40 0.50 radius 0.2 texture: color 0.66 0.64 0.45 :end :end
Sphere: centre 18.80 13.20 0.42 radius 0.3 texture: color 0.73 0.57 0.60 :end :end
Cylinder: start 18.80 14.00 0 end 18.80 14.00 1.10 radius 0.2 texture: color 0.81 0.49 0.75 :end :end
Sphere: centre 18.80 14.80 0.30 radius 0.3 texture: color 0.89 0.41 0.40 :end :end
Cylinder: start 18.80 15.60 0 end 18.80 15.60 0.70 radius 0.2 texture: color 0.96 0.34 0.55 :end :end
Sphere: centre 18.80 16.40 0.48 radius 0.3 texture: color 0.34 0.96 0.70 :end :end
Cylinder: start 18.80 17.20 0 end 18.80 17.20 1.30 radius 0.2 texture: color 0.42 0.88 0.85 :end :end
Sphere: centre 18.80 18.00 0.36 radius 0.3 texture: color 0.50 0.80 0.50 :end :end
Cylinder: start 18.80 18.80 0 end 18.80 18.80 0.90 radius 0.2 texture: color 0.57 0.73 0.65 :end :end
Sphere: centre 18.80 19.60 0.54 radius 0.3 texture: color 0.65 0.65 0.80 :end :end
Cylinder: start 18.80 20.40 0 end 18.80 20.40 0.50 radius 0.2 texture: color 0.73 0.57 0.45 :end :end
Sphere: centre 18.80 21.20 0.42 radius 0.3 texture: color 0.80 0.50 0.60 :end :end
Cylinder: start 18.80 22.00 0 end 18.80 22.00 1.10 radius 0.2 texture: color 0.88 0.42 0.75 :end :end
Sphere: centre 18.80 22.80 0.30 radius 0.3 texture: color 0.96 0.34 0.40 :end :end
Cylinder: start 18.80 23.60 0 end 18.80 23.60 0.70 radius 0.2 texture: color 0.33 0.96 0.55 :end :end
Sphere: centre 18.80 24.40 0.48 radius 0.3 texture: color 0.41 0.89 0.70 :end :end
Cylinder: start 18.80 25.20 0 end 18.80 25.20 1.30 radius 0.2 texture: color 0.49 0.81 0.85 :end :end
Sphere: centre 18.80 26.00 0.36 radius 0.3 texture: color 0.57 0.73 0.50 :end :end
Cylinder: start 18.80 26.80 0 end 18.80 26.80 0.90 radius 0.2 texture: color 0.64 0.66 0.65 :end :end
Sphere: centre 18.80 27.60 0.54 radius 0.3 texture: color 0.72 0.58 0.80 :end :end
Cylinder: start 18.80 28.40 0 end 18.80 28.40 0.50 radius 0.2 texture: color 0.80 0.50 0.45 :end :end
Sphere: centre 18.80 29.20 0.42 radius 0.3 texture: color 0.87 0.43 0.60 :end :end
Cylinder: start 18.80 30.00 0 end 18.80 30.00 1.10 radius 0.2 texture: color 0.95 0.35 0.75 :end :end
Sphere: centre 18.80 30.80 0.30 radius 0.3 texture: color 0.33 0.97 0.40 :end :end
Cylinder: start 18.80 31.60 0 end 18.80 31.60 0.70 radius 0.2 texture: color 0.40 0.90 0.55 :end :end
Box: corners 19.35 -7.85 0 19.85 -7.35 0.60 texture: color 0.39 0.91 0.55 :end :end
Cone: start 19.60 -6.80 0 end 19.60 -6.80 1.10 radius start 0.3 end 0 texture: color 0.47 0.83 0.70 :end :end
Box: corners 19.35 -6.25 0 19.85 -5.75 1.20 texture: color 0.54 0.75 0.85 :end :end
Cone: start 19.60 -5.20 0 end 19.60 -5.20 0.70 radius start 0.3 end 0 texture: color 0.62 0.68 0.50 :end :end
Box: corners 19.35 -4.65 0 19.85 -4.15 0.80 texture: color 0.70 0.60 0.65 :end :end
Cone: start 19.60 -3.60 0 end 19.60 -3.60 1.30 radius start 0.3 end 0 texture: color 0.78 0.52 0.80 :end :end
Box: corners 19.35 -3.05 0 19.85 -2.55 0.40 texture: color 0.85 0.45 0.45 :end :end
Cone: start 19.60 -2.00 0 end 19.60 -2.00 0.90 radius start 0.3 end 0 texture: color 0.93 0.37 0.60 :end :end
Box: corners 19.35 -1.45 0 19.85 -0.95 1.00 texture: color 0.31 0.99 0.75 :end :end
Cone: start 19.60 -0.40 0 end 19.60 -0.40 0.50 radius start 0.3 end 0 texture: color 0.38 0.92 0.40 :end :end
Box: corners 19.35 0.15 0 19.85 0.65 0.60 texture: color 0.46 0.84 0.55 :end :end
Cone: start 19.60 1.20 0 end 19.60 1.20 1.10 radius start 0.3 end 0 texture: color 0.54 0.76 0.70 :end :end
Box: corners 19.35 1.75 0 19.85 2.25 1.20 texture: color 0.61 0.69 0.85 :end :end
Cone: start 19.60 2.80 0 end 19.60 2.80 0.70 radius start 0.3 end 0 texture: color 0.69 0.61 0.50 :end :end
Box: corners 19.35 3.35 0 19.85 3.85 0.80 texture: color 0.77 0.53 0.65 :end :end
Cone: start 19.60 4.40 0 end 19.60 4.40 1.30 radius start 0.3 end 0 texture: color 0.85 0.45 0.80 :end :end
Box: corners 19.35 4.95 0 19.85 5.45 0.40 texture: color 0.92 0.38 0.45 :end :end
Cone: start 19.60 6.00 0 end 19.60 6.00 0.90 radius start 0.3 end 0 texture: color 0.30 1.00 0.60 :end :end
Box: corners 19.35 6.55 0 19.85 7.05 1.00 texture: color 0.38 0.92 0.75 :end :end
Cone: start 19.60 7.60 0 end 19.60 7.60 0.50 radius start 0.3 end 0 texture: color 0.45 0.85 0.40 :end :end
Box: corners 19.35 8.15 0 19.85 8.65 0.60 texture: color 0.53 0.77 0.55 :end :end
Cone: start 19.60 9.20 0 end 19.60 9.20 1.10 radius start 0.3 end 0 texture: color 0.61 0.69 0.70 :end :end
Box: corners 19.35 9.75 0 19.85 10.25 1.20 texture: color 0.69 0.61 0.85 :end :end
Cone: start 19.60 10.80 0 end 19.60 10.80 0.70 radius start 0.3 end 0 texture: color 0.76 0.54 0.50 :end :end
Box: corners 19.35 11.35 0 19.85 11.85 0.80 texture: color 0.84 0.46 0.65 :end :end
Cone: start 19.60 12.40 0 end 19.60 12.40 1.30 radius start 0.3 end 0 texture: color 0.92 0.38 0.80 :end :end
Box: corners 19.35 12.95 0 19.85 13.45 0.40 texture: color 0.99 0.31 0.45 :end :end
Cone: start 19.60 14.00 0 end 19.60 14.00 0.90 radius start 0.3 end 0 texture: color 0.37 0.93 0.60 :end :end
Box: corners 19.35 14.55 0 19.85 15.05 1.00 texture: color 0.45 0.85 0.75 :end :end
Cone: start 19.60 15.60 0 end 19.60 15.60 0.50 radius start 0.3 end 0 texture: color 0.52 0.78 0.40 :end :end
Box: corners 19.35 16.15 0 19.85 16.65 0.60 texture: color 0.60 0.70 0.55 :end :end
Cone: start 19.60 17.20 0 end 19.60 17.20 1.10 radius start 0.3 end 0 texture: color 0.68 0.62 0.70 :end :end
Box: corners 19.35 17.75 0 19.85 18.25 1.20 texture: color 0.75 0.54 0.85 :end :end
Cone: start 19.60 18.80 0 end 19.60 18.80 0.70 radius start 0.3 end 0 texture: color 0.83 0.47 0.50 :end :end
Box: corners 19.35 19.35 0 19.85 19.85 0.80 texture: color 0.91 0.39 0.65 :end :end
Cone: start 19.60 20.40 0 end 19.60 20.40 1.30 radius start 0.3 end 0 texture: color 0.99 0.31 0.80 :end :end
Box: corners 19.35 20.95 0 19.85 21.45 0.40 texture: color 0.36 0.94 0.45 :end :end
Cone: start 19.60 22.00 0 end 19.60 22.00 0.90 radius start 0.3 end 0 texture: color 0.44 0.86 0.60 :end :end
Box: corners 19.35 22.55 0 19.85 23.05 1.00 texture: color 0.52 0.78 0.75 :end :end
Cone: start 19.60 23.60 0 end 19.60 23.60 0.50 radius start 0.3 end 0 texture: color 0.59 0.71 0.40 :end :end
Box: corners 19.35 24.15 0 19.85 24.65 0.60 texture: color 0.67 0.63 0.55 :end :end
Cone: start 19.60 25.20 0 end 19.60 25.20 1.10 radius start 0.3 end 0 texture: color 0.75 0.55 0.70 :end :end
Box: corners 19.35 25.75 0 19.85 26.25 1.20 texture: color 0.82 0.47 0.85 :end :end
Cone: start 19.60 26.80 0 end 19.60 26.80 0.70 radius start 0.3 end 0 texture: color 0.90 0.40 0.50 :end :end
Box: corners 19.35 27.35 0 19.85 27.85 0.80 texture: color 0.98 0.32 0.65 :end :end
Cone: start 19.60 28.40 0 end 19.60 28.40 1.30 radius start 0.3 end 0 texture: color 0.36 0.94 0.80 :end :end
Box: corners 19.35 28.95 0 19.85 29.45 0.40 texture: color 0.43 0.87 0.45 :end :end
Cone: start 19.60 30.00 0 end 19.60 30.00 0.90 radius start 0.3 end 0 texture: color 0.51 0.79 0.60 :end :end
Box: corners 19.35 30.55 0 19.85 31.05 1.00 texture: color 0.59 0.71 0.75 :end :end
Cone: start 19.60 31.60 0 end 19.60 31.60 0.50 radius start 0.3 end 0 texture: color 0.66 0.64 0.40 :end :end
Light: location 20 -30 40 :end
Light: location -30 -10 25 color 0.4 0.4 0.5 :end
Camera: location 0 -16 9 viewpoint 0 10 0 :end
