Sphere: :end
:end
 Light: :end