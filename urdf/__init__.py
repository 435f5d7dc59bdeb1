"""Robot descriptions written for armplan (installed as the data package ``armplan.urdf``)."""
