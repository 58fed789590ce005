"""The generator of scenes/models/, the small glTF 2.0 test models (scripts/make_test_models.py runs it).

The modules, each one concept: ``png`` writes and decodes the 8-bit PNGs; ``patterns`` draws the
textures; ``geometry`` builds the meshes (cube, quad, UV sphere); ``gltf_constants`` holds the glTF
enumerations and the GLB chunk tags; ``document`` assembles a glTF document and lays it out as
embedded .gltf, .glb or external files; ``models`` defines every model and the files they make;
``reader`` reads a model back from its bytes as a loader would, and ``checks`` checks what it reads.
"""
