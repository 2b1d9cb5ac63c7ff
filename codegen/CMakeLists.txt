# URDF + robot configuration -> fixed-size model code (wbc-codegen), and the
# generic runtime-sized model used as its oracle. Host only.
# Empty until the model-generator issue lands.
