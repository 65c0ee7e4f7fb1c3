"""Rotating-drum meshes and exact initial fill: the names of the modules
of the drumCase package, for the scripts that import them from here.

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.

- drumCase.blockMesh: o_grid_counts, block_mesh_dict (the O-grid),
  cartesian_block_mesh_dict and topo_set_dict (the staircase drum);
- drumCase.cellVolumes: FaceTriangles (exact volumes below a plane),
  fill_fraction_field;
- drumCase.drumSurface: drum_section, triangulate_polygon, drum_stl;
- drumCase.snappyDicts: snappy_background, surface_feature_extract_dict,
  snappy_hex_mesh_dict, change_dictionary_dict;
- foamFields: write_scalar_internal_field.
"""
from drumCase.blockMesh import (
    block_mesh_dict, cartesian_block_mesh_dict, o_grid_counts, topo_set_dict)
from drumCase.cellVolumes import (
    FaceTriangles, fill_fraction_field)
from drumCase.drumSurface import (
    drum_section, drum_stl, triangulate_polygon)
from drumCase.snappyDicts import (
    change_dictionary_dict, snappy_background, snappy_hex_mesh_dict,
    surface_feature_extract_dict)
from foamFields import write_scalar_internal_field

__all__ = [
    "block_mesh_dict", "cartesian_block_mesh_dict", "o_grid_counts",
    "topo_set_dict", "FaceTriangles", "fill_fraction_field", "drum_section",
    "drum_stl", "triangulate_polygon", "change_dictionary_dict",
    "snappy_background", "snappy_hex_mesh_dict",
    "surface_feature_extract_dict", "write_scalar_internal_field"]
