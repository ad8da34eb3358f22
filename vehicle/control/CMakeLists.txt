# sources of vehicle/control
