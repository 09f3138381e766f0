target_sources(raylab_core PRIVATE lexer.c parser.c parse_object.c parse_texture.c words.c)
