Sphere:
  radius 2
