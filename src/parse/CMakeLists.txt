target_sources(raylab_core PRIVATE lexer.c parser.c)
