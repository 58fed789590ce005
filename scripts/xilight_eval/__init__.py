"""Evaluation of xilight against a path-traced ground truth.

The modules are small and reused by the scripts and the tests:

- ``gltf``: reads the part of a glTF scene that both renderers must agree on;
- ``mitsuba_scene``: turns it into a Mitsuba 3 scene (geometry, camera,
  materials, emitters) and renders it;
- ``references``: cached ground-truth renders and their measured noise;
- ``visibility``: per-pixel geometry and light visibility by ray casting, for
  the shadow masks;
- ``metrics``: RMSE, relative MSE and FLIP, over the image or a mask;
- ``xilight_runner``: runs ``xilight render`` and reads its image and stats;
- ``sweep``: the speed-against-error sweep over its scenes and points;
- ``indirect``: a scene's indirect-light results read against their targets;
- ``plots``, ``report``: the figures and ``docs/results.md``; the report's
  sections are in ``report_scenes`` (indirect and direct light by scene),
  ``report_thesis`` and ``report_thesis_tables`` (the thesis's Cornell-box
  analysis), its formatting in ``report_format``.
"""
