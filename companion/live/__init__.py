"""The live view: a web page of a flight as it flies or as a replay (feed, server, images, static/)."""
