# module pipeline: sources added as the module lands
