# module grouping: sources added as the module lands
