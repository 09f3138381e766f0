Sphere:
  centre 1 2
:end
 Light: :end