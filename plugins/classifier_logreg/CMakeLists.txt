# plugin classifier_logreg
