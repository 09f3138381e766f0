Sphere
  radius 1
:end
 Light: :end