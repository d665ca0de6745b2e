footfall_add_folder(estimator footfall::estimator)
