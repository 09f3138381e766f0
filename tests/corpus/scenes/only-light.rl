Light: :end
