"""
Writers of a rig's files: the MaxScript, the JSON, preview pictures, and
the safe writing of every output (:mod:`usdlightcut.writers.files`). The USD
layer is written by :mod:`usdlightcut.usd.layer`.

The writers take the lights as plain data (:class:`usdlightcut.core.rig.DistantLight`)
and know nothing of how they were found.
"""

from usdlightcut.writers.files import check_output, save_bytes, save_layer, save_text, write_atomic
from usdlightcut.writers.json_rig import rig_document, rig_json
from usdlightcut.writers.maxscript import max_to_usd, rig_maxscript, usd_to_max

__all__ = [
    "check_output",
    "max_to_usd",
    "rig_document",
    "rig_json",
    "rig_maxscript",
    "save_bytes",
    "save_layer",
    "save_text",
    "usd_to_max",
    "write_atomic",
]
