Sphere:
  raduis 2
:end
 Light: :end