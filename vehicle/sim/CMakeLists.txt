# sources of vehicle/sim
