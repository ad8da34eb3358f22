# sources of vehicle/safety
