"""The camera: frames cut from the field's orthomosaic, and the stream server that sends them."""
