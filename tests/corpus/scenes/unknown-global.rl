Globals:
  picsize 320
:end
Sphere: :end Light: :end