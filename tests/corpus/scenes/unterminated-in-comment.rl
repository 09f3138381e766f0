Light: :end
Sphere: # a comment that runs to the end of the file