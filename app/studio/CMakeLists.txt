# SparseDG Studio is added in its own issue; this file keeps the layout in place.
