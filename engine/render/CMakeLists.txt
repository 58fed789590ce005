# (filled in by the owner of engine/render)
