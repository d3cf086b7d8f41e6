"""
The USD-free core: from a latlong map to lights
===============================================

``projection`` (directions and solid angles per texel) → ``sampling``
(regions of the sphere) → ``lights`` (one light per region) → ``fit`` (the
lights fitted to the dome's irradiance); ``cut`` runs them in that order.
``rig`` is the data they exchange, ``colour`` the colour spaces and
luminance, ``geometry`` frames and cones, ``irradiance`` the closed forms of
irradiance from block moments and caps (shared by the fit and the
evaluator), ``animation`` animated emission carried onto the lights,
``effects`` the scene's vocabulary, ``methods`` and ``profiles`` the
registries of conversion methods and renderer readings. Nothing here imports USD or anything of usdlightcut
outside this package.
"""
