# (filled in by the owner of shaders)
