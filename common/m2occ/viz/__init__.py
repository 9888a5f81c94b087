"""What people look at: a grid as a PNG (``render``) and frames as Foxglove messages and MCAP recordings (``foxglove``)."""
