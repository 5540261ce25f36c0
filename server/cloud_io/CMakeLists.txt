# module cloud_io: sources added as the module lands
