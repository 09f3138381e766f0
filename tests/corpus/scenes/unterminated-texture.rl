Sphere: texture: color 1 1 1
