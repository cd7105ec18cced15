# The models a controller is set up for: the robot it flies and the sonar whose max range means
# "no echo". A job gives the controller the condition's composed robot and sonar instead
# (experiments/job.make_controllers), so a robot.* or sonar.* override reaches it.
robot: sur                       # conf/robot
sonar: us1000                    # conf/sonar
