# A scene for the editor tests: every kind of word, the three comment
# styles, numbers in every form, and words that only look like keywords.
GLOBALS: picwidth 320 PicHeight 240 ; a comment after values
  gamma sRGB  format tga  rendermethod quick
:end
* a star comment line
Sphere: centre 0 0 -0.5 radius .5
  texture: pattern Checker colormap 2 0 0 0 1 1 0 1 0 ambient 5. :end
  texture: image: tga tile.iff matype planar :end :end
  transform: scale 1e-3 +2 2 rotate 0 0 90 :end
:End
Light: location 2#big 0 size # a comment between a keyword and its value
  1 :end
