/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | rotatingGranularInterFoam
   \\    /   O peration     |
    \\  /    A nd           | An add-on to OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
    GPL-3.0-or-later.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any
    later version. It is distributed in the hope that it will be useful, but
    WITHOUT ANY WARRANTY; see <http://www.gnu.org/licenses/>.

Class
    Foam::cyclicGravitySplit

Description
    Splits gravity into the part a periodic p_rgh can carry and the part it
    cannot: g = g_perp + g_par, g_par = P & g with P the projector onto the
    separation vectors of the mesh's translational coupled patches (cyclic,
    cyclicAMI and their processor versions; rotational cyclics are
    ignored). g_perp stays in the potential gh; g_par, along which g.r is
    not periodic, is an explicit body force rho g_par (see the solver). The
    method: doc/rotatingFrame.md section 2.

Usage
    Nothing to set: constructed from the mesh.
    \verbatim
    cyclicGravitySplit split(mesh);
    split.writeInfo(Info);
    const vector gPar = split.parallel(g);
    \endverbatim

SourceFiles
    cyclicGravitySplit.C

\*---------------------------------------------------------------------------*/

#ifndef cyclicGravitySplit_H
#define cyclicGravitySplit_H

#include "fvMesh.H"
#include "symmTensor.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class cyclicGravitySplit Declaration
\*---------------------------------------------------------------------------*/

class cyclicGravitySplit
{
    // Private Data

        //- Orthonormal basis of the periodic (translational) directions
        List<vector> directions_;

        //- Names of the patches each direction came from
        List<wordList> patchNames_;

        //- Projector onto the periodic directions
        symmTensor P_;


public:

    // Constructors

        //- Construct from the mesh (parallel: gathers over processors)
        explicit cyclicGravitySplit(const polyMesh& mesh);


    // Member Functions

        //- Any periodic direction?
        bool active() const
        {
            return directions_.size() > 0;
        }

        //- Orthonormal periodic directions
        const List<vector>& directions() const
        {
            return directions_;
        }

        //- Projector onto the periodic directions
        const symmTensor& P() const
        {
            return P_;
        }

        //- Component of g along the periodic directions
        vector parallel(const vector& g) const
        {
            return P_ & g;
        }

        //- Component of g normal to the periodic directions
        vector normal(const vector& g) const
        {
            return g - (P_ & g);
        }

        //- Report the directions found
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
