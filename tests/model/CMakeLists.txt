footfall_add_folder(model footfall::model)
