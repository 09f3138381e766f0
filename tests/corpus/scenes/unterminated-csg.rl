Light: :end
Csg: Sphere: :end and Box: :end
