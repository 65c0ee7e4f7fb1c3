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

\*---------------------------------------------------------------------------*/

#include "interpolationCellGradient.H"
#include "gradScheme.H"
#include "IStringStream.H"

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

template<class Type>
Foam::interpolationCellGradient<Type>::interpolationCellGradient
(
    const GeometricField<Type, fvPatchField, volMesh>& psi
)
:
    interpolation<Type>(psi)
{
    // The scheme is fixed (not read from fvSchemes): the interpolation must
    // not depend on the case's choice of gradient
    IStringStream scheme("leastSquares");
    gradPsi_ = fv::gradScheme<Type>::New(psi.mesh(), scheme)().grad
    (
        psi,
        "interpolationCellGradient(" + psi.name() + ')'
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Type Foam::interpolationCellGradient<Type>::interpolate
(
    const vector& position,
    const label celli,
    const label facei
) const
{
    return
        this->psi_[celli]
      + ((position - this->psi_.mesh().C()[celli]) & gradPsi_()[celli]);
}


// ************************************************************************* //
