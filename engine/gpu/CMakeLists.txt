# (filled in by the owner of engine/gpu)
