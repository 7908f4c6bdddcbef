building_name: x
