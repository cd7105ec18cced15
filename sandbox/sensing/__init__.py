"""What the robots sense, read from the world after each control period: the sonar and the other
sensors (``sonar``, ``compass``, ``neighbours``, ``dvl``), their list and registry (``sensors``),
the set a world's robots carry (``rig``), the compiled ray kernels (``raycast``), the other
robots' pings (``crosstalk``) and the observation they make together (``observe``)."""
