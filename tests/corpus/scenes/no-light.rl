Sphere: :end
