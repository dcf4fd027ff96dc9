"""The 3D viewer: a viser web app that shows a run live to a browser holding its link."""
