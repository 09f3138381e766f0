Spehre:
:end
 Light: :end