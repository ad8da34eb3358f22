# unit tests of server: scorpion_add_unit_test(server <files>)
