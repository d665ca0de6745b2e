footfall_add_folder(control "footfall::control;footfall::model")
