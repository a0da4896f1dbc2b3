"""
The stations: the web page (server and commands, ROS-free) and the terminal teleop.

The ROS side is rescue_sim.nodes.station_node (the page) and rescue_sim.cli.teleop.
"""
