"""Drawing: a frame of the world with pygame (``render``) and an episode saved as a GIF or MP4
(``record``)."""
