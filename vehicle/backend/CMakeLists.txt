# sources of vehicle/backend
