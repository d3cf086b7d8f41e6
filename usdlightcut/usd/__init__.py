"""
Everything that speaks USD
==========================

``stage`` opens a stage and reads its dome, ``scene`` reads what the dome
lights (surfaces, materials, cameras), ``schema`` registers the provenance
schema, ``layer`` writes the rig layer and the wrapper stage, ``rig_reader``
reads a rig's lights back as a renderer reads UsdLux. Nothing here knows how
the lights are found.
"""
