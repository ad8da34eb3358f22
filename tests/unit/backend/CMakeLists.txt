# unit tests of backend: scorpion_add_unit_test(backend <files>)
