# module synth: sources added as the module lands
