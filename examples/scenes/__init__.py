"""The example scenes (YAML/JSON), shipped as the package data ``armplan.scenes``: the
benchmarks' default inputs, and what ``--scene NAME`` finds when no file ``NAME`` exists
(:func:`armplan.collision.scene.shipped_folder`)."""
